// A dead client costs nothing for long (issue 17 item 4): in sync mode a
// client that has missed 3 cycles in a row is no longer waited for, the
// game goes on at full speed, and a restarted client's (reconnect TEAM
// UNUM) takes its player over.
#include <gtest/gtest.h>
#include <poll.h>

#include <chrono>
#include <thread>

#include "icp/sim/server.hpp"
#include "server_thread.hpp"
#include "udp_test_client.hpp"

namespace icp::sim {
namespace {

using test_support::Client;
using Clock = std::chrono::steady_clock;

constexpr int kSynchTimeoutMs = 300;

class DeadClient : public ::testing::Test {
 protected:
  static protocol::ServerParams params() {
    protocol::ServerParams sp;
    sp.noise = false;
    sp.synch_timeout_ms = kSynchTimeoutMs;
    return sp;
  }
  static constexpr const char* kJson =
      R"({"name": "t", "play_mode": "before_kick_off", "ball": {"pos": [0, 0]},
      "teams": {"left": {"name": "Ours", "players": [
        {"unum": 4, "control": "external", "pos": [-5, 0]},
        {"unum": 5, "control": "external", "pos": [-9, 0]}]}}})";
  Client join(const std::string& hello, const std::string& answer) {
    Client c;
    c.server = protocol::make_endpoint("127.0.0.1", server->player_port());
    c.send(hello);
    EXPECT_EQ(c.receive(), answer);  // the first reply
    return c;
  }
  /// Waits for the client's next (think) and answers it; the time it came.
  static Clock::time_point answer_think(Client& c) {
    EXPECT_TRUE(c.receive_starting("(think)", 200));
    const auto t = Clock::now();
    c.send("(done)");
    return t;
  }
  /// Reads what is there without answering (a client that stopped).
  static void ignore(Client& c) {
    while (c.receive(0)) {
    }
  }
  static double ms(Clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
  }
  test_support::ServerThread server{test_support::test_options(2, 10000), params(), kJson};
};

TEST_F(DeadClient, IsDroppedAfterThreeMissedCyclesAndTheGameGoesOnAtFullSpeed) {
  Client a = join("(init Ours (version 15))", "(init l 4 before_kick_off)");
  Client b = join("(init Ours (version 15))", "(init l 5 before_kick_off)");
  // Both answer cycle 0; a reconnect to a player whose client answers is refused.
  answer_think(a);
  answer_think(b);
  join("(reconnect Ours 5)", "(error reconnect)");

  // b dies: a goes on answering. Cycles 1-3 wait for b's timeout, then no more.
  std::vector<Clock::time_point> thinks;
  for (int k = 0; k < 12; ++k) {
    thinks.push_back(answer_think(a));
    ignore(b);
  }
  EXPECT_EQ(server->dropped_clients(), 1);
  int slow = 0;
  for (std::size_t k = 1; k < thinks.size(); ++k) {
    const double gap = ms(thinks[k] - thinks[k - 1]);
    if (gap > kSynchTimeoutMs / 2.0) ++slow;
    if (k >= 5) {
      EXPECT_LT(gap, kSynchTimeoutMs / 2.0) << "cycle " << k;
    }
  }
  EXPECT_EQ(slow, Server::kMissedCyclesToDrop);

  // A restarted b takes its player over and is waited for again.
  Client b2 = join("(reconnect Ours 5)", "(reconnect l before_kick_off)");
  EXPECT_EQ(server->reconnects(), 1);
  answer_think(a);
  const auto before = Clock::now();
  ASSERT_TRUE(b2.receive_starting("(think)", 200));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  b2.send("(done)");
  const auto next = answer_think(a);
  EXPECT_GT(ms(next - before), 90.0);  // the cycle waited for b2's (done)
  answer_think(b2);
  const auto fs = b2.receive_starting("(fullstate");
  ASSERT_TRUE(fs);
  EXPECT_NE(fs->find("((p l 5 0) -9 0 "), std::string::npos) << *fs;  // same player, in place
  EXPECT_EQ(server->game().claimed_slot_count(), 2u);
}

}  // namespace
}  // namespace icp::sim
