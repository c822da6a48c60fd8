#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

/// The UDP endpoint of both the server and the players: a non-blocking IPv4
/// socket that owns its descriptor.
namespace icp::protocol {

struct Endpoint {
  sockaddr_in addr{};
  bool operator==(const Endpoint& o) const {
    return addr.sin_addr.s_addr == o.addr.sin_addr.s_addr && addr.sin_port == o.addr.sin_port;
  }
  std::string to_string() const;
};

/// rcssserver's largest message (MaxMesg), in either direction: a datagram
/// longer than this is not a message of the protocol. rcssserver reads only
/// its first 8,192 bytes; our server refuses it whole (SIM.md).
inline constexpr std::size_t kMaxMessageSize = 8192;

struct Datagram {
  std::string text;
  Endpoint from;
};

class UdpSocket {
 public:
  /// Binds to `host`:`port` (port 0: any free port); throws std::system_error.
  UdpSocket(const std::string& host, std::uint16_t port);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  int fd() const { return fd_; }
  /// The bound port.
  std::uint16_t port() const { return port_; }

  /// Sends one datagram (with rcssserver's trailing NUL when `nul`); false on failure.
  bool send_to(const Endpoint& to, std::string_view text, bool nul = true) const;
  /// One pending datagram, or nullopt when none is waiting.
  std::optional<Datagram> receive() const;
  /// Waits at most `timeout_ms` for a datagram; true when one is waiting.
  bool wait_readable(int timeout_ms) const;

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

/// Resolves an IPv4 address or a host name and a port to an endpoint;
/// throws std::invalid_argument.
Endpoint make_endpoint(const std::string& host, std::uint16_t port);

}  // namespace icp::protocol
