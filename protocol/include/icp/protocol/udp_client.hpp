#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "icp/protocol/udp_socket.hpp"

/// A client's end of the protocol: a socket on a free local port talking to
/// one server whose address may change (rcssserver answers `init` from a
/// port of its own for that client).
namespace icp::protocol {

class UdpClient {
 public:
  /// Resolves the server's `host` and `port`; throws std::invalid_argument
  /// or std::system_error.
  UdpClient(const std::string& host, std::uint16_t port);

  /// Sends `text` with rcssserver's trailing NUL; throws std::system_error.
  void send(std::string_view text) const;
  /// Waits at most `timeout_ms` for a datagram, without its trailing NULs;
  /// takes its sender as the server from now on when `adopt_sender`.
  std::optional<std::string> receive(int timeout_ms, bool adopt_sender = false);

  const Endpoint& server() const { return server_; }

 private:
  UdpSocket socket_;
  Endpoint server_;
};

}  // namespace icp::protocol
