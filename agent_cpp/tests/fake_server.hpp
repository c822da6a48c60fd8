#pragma once

// Test helper: a stand-in for the synchronous soccer server over UDP that a
// basic agent connects to, for tests that drive the body cycle by cycle.
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "icp/protocol/udp_socket.hpp"

namespace icp::agent::testing {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// A full state of cycle `cycle`: player l 2 at (-5, 0), the ball at the centre.
inline std::string fullstate(int cycle) {
  return "(fullstate " + std::to_string(cycle) +
         " (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0)"
         " (arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 0 0 0 0)"
         " ((p l 2 0) -5 0 0 0 0 0 (stamina 8000 1 1 130600)))";
}

/// A stand-in for the synchronous server: answers the agent's init, sends a
/// cycle's full state and (think), and reads what the agent sends back.
class FakeServer {
 public:
  std::uint16_t port() const { return socket_.port(); }

  void accept() {
    for (auto text = receive(3000ms); text; text = receive(3000ms)) {
      if (text->rfind("(init", 0) == 0) {
        socket_.send_to(peer_, "(init l 2 play_on)");
        return;
      }
    }
    FAIL() << "the agent did not send init";
  }

  void send(const std::string& text) { socket_.send_to(peer_, text); }

  void cycle(int t) {
    socket_.send_to(peer_, fullstate(t));
    socket_.send_to(peer_, "(think)");
  }

  /// The next datagram within `timeout`, without rcssserver's trailing NUL.
  std::optional<std::string> receive(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      if (auto d = socket_.receive()) {
        peer_ = d->from;
        std::string text = d->text;
        while (!text.empty() && text.back() == '\0') text.pop_back();
        return text;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) return std::nullopt;
      socket_.wait_readable(static_cast<int>(left));
    }
  }

  /// Waits at most `timeout` for (done); what came before it is in `before`.
  bool await_done(std::chrono::milliseconds timeout, std::vector<std::string>& before) {
    const auto deadline = Clock::now() + timeout;
    for (;;) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      if (left <= 0ms) return false;
      auto text = receive(left);
      if (!text) return false;
      if (*text == "(done)") return true;
      before.push_back(*text);
    }
  }

 private:
  icp::protocol::UdpSocket socket_{"127.0.0.1", 0};
  icp::protocol::Endpoint peer_{};
};

}  // namespace icp::agent::testing
