// Stray datagrams do not change a run (issue 17 item 2): a per-client port
// takes only its client's datagrams, the trainer port one trainer at a
// time, and one source address and port gets one player.
#include <gtest/gtest.h>

#include <thread>

#include "icp/sim/server.hpp"
#include "server_thread.hpp"
#include "udp_test_client.hpp"

namespace icp::sim {
namespace {

using test_support::Client;

class StrayDatagrams : public ::testing::Test {
 protected:
  void start(int wait_clients) {
    protocol::ServerParams sp;
    sp.noise = false;
    sp.synch_timeout_ms = 20000;    // a cycle that advances did so because all were done
    sp.half_time_cycles = 1000000;  // free running (no one to wait for) it must not end soon
    const char* json = R"({"name": "t", "play_mode": "before_kick_off", "ball": {"pos": [0, 0]},
      "teams": {"left": {"name": null, "players": [
        {"unum": 4, "control": "external", "pos": [-5, 0]},
        {"unum": 5, "control": "external", "pos": [-9, 0]}]}}})";
    server = std::make_unique<test_support::ServerThread>(
        test_support::test_options(wait_clients, 10000), sp, json);
  }
  Client to_player_port() {
    Client c;
    c.server = protocol::make_endpoint("127.0.0.1", (*server)->player_port());
    return c;
  }
  /// The cycle of the trainer's next `(ok look T ...)`.
  static int look_time(Client& t) {
    t.send("(look)");
    for (int k = 0; k < 50; ++k) {
      const auto m = t.receive(1000);
      if (!m) break;
      if (m->rfind("(ok look ", 0) == 0) return std::stoi(m->substr(9));
    }
    return -1;
  }
  /// The messages that arrive within a short while.
  static std::vector<std::string> drain(Client& c, int ms = 300) {
    std::vector<std::string> out;
    while (auto m = c.receive(ms)) out.push_back(*m);
    return out;
  }
  static int count_prefix(const std::vector<std::string>& ms, const std::string& prefix) {
    return static_cast<int>(std::count_if(
        ms.begin(), ms.end(), [&](const std::string& m) { return m.rfind(prefix, 0) == 0; }));
  }
  std::unique_ptr<test_support::ServerThread> server;
};

TEST_F(StrayDatagrams, ALookFromAnotherPortDoesNotReplaceTheTrainer) {
  start(0);
  Client trainer;
  trainer.server = protocol::make_endpoint("127.0.0.1", (*server)->trainer_port());
  trainer.send("(init (version 15))");
  ASSERT_EQ(trainer.receive_starting("(init"), "(init ok)");
  ASSERT_TRUE(trainer.receive_starting("(think)"));  // from now on it is waited for
  const int t0 = look_time(trainer);
  ASSERT_GE(t0, 0);

  Client stray;
  stray.server = trainer.server;
  stray.send("(look)");
  EXPECT_EQ(stray.receive_starting("(error"), "(error trainer_busy)");
  stray.server = trainer.server;
  stray.send("(init (version 15))");
  EXPECT_EQ(stray.receive_starting("(error"), "(error trainer_busy)");
  EXPECT_EQ(count_prefix(drain(stray), "(ok"), 0);

  // Still waited for: the cycle does not move until the trainer is done
  // (the stray (look) made a free-running server of it before).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(look_time(trainer), t0);
  trainer.send("(done)");
  ASSERT_TRUE(trainer.receive_starting("(think)"));
  EXPECT_EQ(look_time(trainer), t0 + 1);
  EXPECT_EQ((*server)->stray_datagrams(), 2);
  EXPECT_EQ((*server)->protocol_errors(), 0);

  // After its (bye) the port is free for the next trainer.
  trainer.send("(bye)");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  Client next;
  next.server = trainer.server;
  next.send("(init (version 15))");
  EXPECT_EQ(next.receive_starting("(init"), "(init ok)");
}

TEST_F(StrayDatagrams, ADatagramFromAnotherSourceToAPlayersPortIsRefused) {
  start(2);
  Client player = to_player_port();
  player.send("(init Ours (version 15))");
  ASSERT_EQ(player.receive(), "(init l 4 before_kick_off)");
  Client other = to_player_port();
  other.send("(init Ours (version 15))");
  ASSERT_EQ(other.receive(), "(init l 5 before_kick_off)");
  // Cycle 0 runs; both players get a (think).
  ASSERT_TRUE(player.receive_starting("(think)"));
  ASSERT_TRUE(other.receive_starting("(think)"));
  other.send("(done)");

  Client stray;
  stray.server = player.server;  // player 4's own port
  stray.send("(move -30 10)(done)");
  EXPECT_EQ(stray.receive(), "(error not_your_port)");
  // No stream for the stray, and its (done) did not end player 4's cycle.
  const auto stray_got = drain(stray);
  EXPECT_TRUE(stray_got.empty()) << stray_got.front();
  EXPECT_EQ(count_prefix(drain(player), "(fullstate"), 0);
  EXPECT_EQ((*server)->stray_datagrams(), 1);

  // Player 4's own (done): the next cycle comes to it, not to the stray,
  // and player 4 was not moved.
  player.send("(done)");
  const auto fs = player.receive_starting("(fullstate 1 ");
  ASSERT_TRUE(fs);
  EXPECT_NE(fs->find("((p l 4 0) -5 0 "), std::string::npos) << *fs;
  EXPECT_TRUE(drain(stray).empty());
}

TEST_F(StrayDatagrams, OneSourcePortCannotClaimTwoPlayerSlots) {
  start(2);
  Client player = to_player_port();
  player.send("(init Ours (version 15))");
  ASSERT_EQ(player.receive(), "(init l 4 before_kick_off)");
  player.server = protocol::make_endpoint("127.0.0.1", (*server)->player_port());
  player.send("(init Ours (version 15))");
  EXPECT_EQ(player.receive_starting("(error"), "(error already_connected)");
  player.server = protocol::make_endpoint("127.0.0.1", (*server)->player_port());
  player.send("(reconnect Ours 5)");
  EXPECT_EQ(player.receive_starting("(error"), "(error already_connected)");
  EXPECT_EQ((*server)->game().claimed_slot_count(), 1u);
  EXPECT_EQ((*server)->stray_datagrams(), 2);
  // The second slot is still there for a second client.
  Client other = to_player_port();
  other.send("(init Ours (version 15))");
  EXPECT_EQ(other.receive(), "(init l 5 before_kick_off)");
}

}  // namespace
}  // namespace icp::sim
