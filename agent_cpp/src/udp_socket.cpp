#include "icp/agent/udp_socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace icp::agent {

UdpSocket::UdpSocket(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const int rc = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res);
  if (rc != 0 || res == nullptr)
    throw std::runtime_error("cannot resolve server host '" + host + "': " + gai_strerror(rc));
  std::memcpy(&peer_, res->ai_addr, sizeof peer_);
  freeaddrinfo(res);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_ANY);
  local.sin_port = 0;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error(std::string("bind: ") + std::strerror(err));
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSocket::send(const std::string& text) {
  const ssize_t n = ::sendto(fd_, text.c_str(), text.size() + 1, 0, reinterpret_cast<const sockaddr*>(&peer_),
                             sizeof peer_);
  if (n < 0) throw std::runtime_error(std::string("sendto: ") + std::strerror(errno));
}

std::optional<std::string> UdpSocket::receive(int timeout_ms, bool adopt_sender) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r <= 0) return std::nullopt;
  char buf[65536];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = ::recvfrom(fd_, buf, sizeof buf - 1, 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) return std::nullopt;
  if (adopt_sender) peer_ = from;
  std::size_t size = static_cast<std::size_t>(n);
  while (size > 0 && buf[size - 1] == '\0') --size;
  return std::string(buf, size);
}

}  // namespace icp::agent
