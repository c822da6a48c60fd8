#include "icp/sim/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace icp::sim {

std::string Endpoint::to_string() const {
  char buf[INET_ADDRSTRLEN] = {0};
  inet_ntop(AF_INET, &addr.sin_addr, buf, sizeof buf);
  return std::string(buf) + ":" + std::to_string(ntohs(addr.sin_port));
}

Endpoint make_endpoint(const std::string& host, std::uint16_t port) {
  Endpoint e;
  e.addr.sin_family = AF_INET;
  e.addr.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &e.addr.sin_addr) != 1) {
    throw std::invalid_argument("not an IPv4 address: '" + host + "'");
  }
  return e;
}

UdpSocket::UdpSocket(const std::string& host, std::uint16_t port) {
  const Endpoint local = make_endpoint(host, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "socket");
  int size = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local.addr), sizeof local.addr) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::system_error(err, std::generic_category(),
                            "bind " + host + ":" + std::to_string(port));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), port_(other.port_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    port_ = other.port_;
  }
  return *this;
}

bool UdpSocket::send_to(const Endpoint& to, std::string_view text, bool nul) const {
  std::string buf(text);
  if (nul) buf.push_back('\0');
  const ssize_t n = ::sendto(fd_, buf.data(), buf.size(), 0,
                             reinterpret_cast<const sockaddr*>(&to.addr), sizeof to.addr);
  return n == static_cast<ssize_t>(buf.size());
}

std::optional<Datagram> UdpSocket::receive() const {
  char buf[8192];
  Datagram d;
  socklen_t len = sizeof d.from.addr;
  const ssize_t n =
      ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&d.from.addr), &len);
  if (n < 0) return std::nullopt;
  d.text.assign(buf, static_cast<std::size_t>(n));
  return d;
}

}  // namespace icp::sim
