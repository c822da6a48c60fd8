#pragma once

#include <netinet/in.h>

#include <optional>
#include <string>

namespace icp::agent {

/// RAII UDP socket on an ephemeral local port, talking to one peer that may
/// change address (the soccer server answers `init` from a per-client port).
class UdpSocket {
 public:
  /// Resolves `host` (numeric or name) and `port`; throws std::runtime_error.
  UdpSocket(const std::string& host, int port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sends `text` plus a terminating NUL, as rcssserver clients do.
  void send(const std::string& text);
  /// Waits at most `timeout_ms` for a datagram; remembers its sender as the peer if `adopt_sender`.
  std::optional<std::string> receive(int timeout_ms, bool adopt_sender = false);

 private:
  int fd_ = -1;
  sockaddr_in peer_{};
};

}  // namespace icp::agent
