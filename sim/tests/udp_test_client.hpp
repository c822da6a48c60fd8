#pragma once

// A player or trainer client of the tests: a UDP socket that adopts the
// port the server answers from (the per-client port after (init)).
#include <poll.h>

#include <optional>
#include <string>

#include "icp/protocol/udp_socket.hpp"

namespace icp::sim::test_support {

struct Client {
  protocol::UdpSocket socket{"127.0.0.1", 0};
  protocol::Endpoint server;

  std::optional<std::string> receive(int timeout_ms = 3000) {
    pollfd fd{socket.fd(), POLLIN, 0};
    if (::poll(&fd, 1, timeout_ms) <= 0) return std::nullopt;
    auto d = socket.receive();
    if (!d) return std::nullopt;
    server = d->from;  // replies come from the per-client port
    std::string t = d->text;
    while (!t.empty() && t.back() == '\0') t.pop_back();
    return t;
  }
  /// The next message that starts with `prefix`, skipping the others.
  std::optional<std::string> receive_starting(const std::string& prefix, int tries = 50) {
    for (int k = 0; k < tries; ++k) {
      auto m = receive();
      if (!m) return std::nullopt;
      if (m->rfind(prefix, 0) == 0) return m;
    }
    return std::nullopt;
  }
  void send(const std::string& text) { socket.send_to(server, text); }
};

}  // namespace icp::sim::test_support
