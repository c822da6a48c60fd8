// The server answers where rcssserver answers and is silent where it is
// (issue 16 item 8): (ok synch_see), (ok gaussian_see), (ok clang ...), the
// compression warning, illegal_command_form for an unknown player command,
// and see_global every cycle to a trainer that said (eye on).
#include <gtest/gtest.h>

#include <variant>

#include "icp/protocol/server_message_parser.hpp"
#include "icp/sim/server.hpp"
#include "server_thread.hpp"
#include "udp_test_client.hpp"

namespace icp::sim {
namespace {

using test_support::Client;

const char* kOne = R"({"name": "t", "play_mode": "before_kick_off", "ball": {"pos": [0, 0]},
  "teams": {"left": {"name": null, "players": [{"unum": 4, "control": "external", "pos": [-5, 0]}]}}})";

bool is_cycle_message(const std::string& m) {
  for (const char* head : {"(sense_body", "(fullstate", "(think", "(hear", "(see ", "(see_global"}) {
    if (m.rfind(head, 0) == 0) return true;
  }
  return false;
}

/// The next message that is not one of a cycle's (a reply to a command).
std::optional<std::string> next_reply(Client& c) {
  for (int k = 0; k < 50; ++k) {
    auto m = c.receive(2000);
    if (!m) return std::nullopt;
    if (!is_cycle_message(*m)) return m;
  }
  return std::nullopt;
}

TEST(RcssserverReplies, PlayerCommandsAreAnsweredAsRcssserverAnswersThem) {
  protocol::ServerParams sp;
  sp.noise = false;
  test_support::ServerThread server(test_support::test_options(1, 10000, false), sp, kOne);
  Client c;
  c.server = protocol::make_endpoint("127.0.0.1", server->player_port());
  c.send("(init Ours (version 15))");
  ASSERT_EQ(c.receive(), "(init l 4 before_kick_off)");
  ASSERT_TRUE(c.receive_starting("(player_type"));
  // (attentionto off) and (ear (on our)) are silent on rcssserver: the first
  // reply is the one to (synch_see).
  c.send("(attentionto off)");
  c.send("(ear (on our))");
  c.send("(synch_see)");
  EXPECT_EQ(next_reply(c), "(ok synch_see)");
  c.send("(gaussian_see)");
  EXPECT_EQ(next_reply(c), "(ok gaussian_see)");
  c.send("(clang (ver 7 8))");
  EXPECT_EQ(next_reply(c), "(ok clang (ver 7 8))");
  c.send("(compression 1)");
  EXPECT_EQ(next_reply(c), "(warning compression_unsupported)");
  c.send("(fly 10)");
  EXPECT_EQ(next_reply(c), "(error illegal_command_form)");
  server.stop();
}

TEST(RcssserverReplies, ATrainerWithEyeOnGetsSeeGlobalEveryCycle) {
  protocol::ServerParams sp;
  sp.noise = false;
  sp.half_time_cycles = 1000000;
  test_support::ServerThread server(test_support::test_options(0, 10000, false), sp, kOne);
  Client t;
  t.server = protocol::make_endpoint("127.0.0.1", server->trainer_port());
  t.send("(eye on)");
  ASSERT_EQ(t.receive(), "(ok eye on)");
  std::vector<int> times;
  for (int k = 0; k < 50 && times.size() < 3; ++k) {
    const auto m = t.receive(2000);
    ASSERT_TRUE(m);
    if (m->rfind("(see_global ", 0) != 0) continue;
    const auto parsed = protocol::parse_server_message(*m);
    ASSERT_TRUE(parsed) << *m;
    const auto* look = std::get_if<protocol::LookReply>(&*parsed);
    ASSERT_NE(look, nullptr) << *m;
    EXPECT_TRUE(look->see_global);
    EXPECT_EQ(look->goal_l, Eigen::Vector2d(-52.5, 0));
    ASSERT_EQ(look->players.size(), 0u) << *m;  // no client: the slot is not on the field
    times.push_back(look->time);
  }
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[1], times[0] + 1);
  EXPECT_EQ(times[2], times[1] + 1);
  // A trainer hears the referee as rcssserver tells it: name before time.
  t.send("(ear on)");
  t.send("(start)");
  bool heard = false;
  for (int k = 0; k < 50 && !heard; ++k) {
    const auto m = t.receive(2000);
    ASSERT_TRUE(m);
    heard = m->rfind("(hear referee ", 0) == 0 && m->find(" kick_off_l)") != std::string::npos;
  }
  EXPECT_TRUE(heard);
  t.send("(eye off)");
  EXPECT_EQ(next_reply(t), "(ok eye off)");
  server.stop();
}

// A v19 client's change_focus moves its focus point as rcssserver's does
// (the second sense_body rcssserver 19 sent after (change_focus 10 20)).
TEST(RcssserverReplies, ChangeFocusMovesTheFocusPointOfAV19Client) {
  protocol::ServerParams sp;
  sp.noise = false;
  test_support::ServerThread server(test_support::test_options(1, 10000, true), sp, kOne);
  Client c;
  c.server = protocol::make_endpoint("127.0.0.1", server->player_port());
  c.send("(init Ours (version 19))");
  ASSERT_EQ(c.receive(), "(init l 4 before_kick_off)");
  ASSERT_TRUE(c.receive_starting("(think)"));
  c.send("(change_focus 10 20)(done)");
  const auto sb = c.receive_starting("(sense_body");
  ASSERT_TRUE(sb);
  EXPECT_NE(sb->find("(change_focus 1)"), std::string::npos) << *sb;
  EXPECT_NE(sb->find("(focus_point 10 20))"), std::string::npos) << *sb;
  server.stop();
}

}  // namespace
}  // namespace icp::sim
