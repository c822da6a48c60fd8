// A UDP client in synchronous mode: connects, moves, dashes and reads its
// position back from the fullstate messages, against the real server loop.
#include <gtest/gtest.h>
#include <poll.h>

#include <thread>

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/sexp.hpp"
#include "icp/sim/server.hpp"
#include "server_thread.hpp"
#include "udp_test_client.hpp"

namespace icp::sim {
namespace {

const char* kScenario = R"({
  "name": "udp_test",
  "play_mode": "before_kick_off",
  "auto_kick_off": 3,
  "cycle_limit": 25,
  "ball": {"pos": [0, 0]},
  "teams": {"left": {"name": null, "players": [
    {"unum": 7, "control": "external", "pos": [-30, 20], "body": 0}]}}
})";

using test_support::Client;

/// Own position from a fullstate message: the ((p l 7 0) x y ...) entry.
std::optional<Eigen::Vector2d> own_position(const std::string& fullstate) {
  const auto r = protocol::read_sexps(fullstate);
  if (!r.ok() || r.forms.empty()) return std::nullopt;
  for (const protocol::SExp& e : r.forms[0].items) {
    if (e.is_list() && e.items.size() >= 3 && to_string(e.items[0]) == "(p l 7 0)") {
      double x = 0, y = 0;
      protocol::parse_number(e.items[1].text, x);
      protocol::parse_number(e.items[2].text, y);
      return Eigen::Vector2d(x, y);
    }
  }
  return std::nullopt;
}

TEST(UdpSync, ClientConnectsMovesDashesAndReadsItsPositionBack) {
  ServerOptions opt;
  opt.player_port = 0;
  opt.trainer_port = 0;
  opt.sync = true;
  opt.quiet = true;
  opt.connect_timeout_ms = 5000;
  protocol::ServerParams sp;
  sp.noise = false;
  Server server(opt, sp, parse_scenario(kScenario, "udp_test"));
  std::atomic<bool> stop{false};
  int rc = -1;
  std::thread loop([&] { rc = server.run(stop); });

  Client c;
  c.server = protocol::make_endpoint("127.0.0.1", server.player_port());
  c.send("(init Tester (version 15))");
  const auto init = c.receive();
  ASSERT_TRUE(init);
  EXPECT_EQ(*init, "(init l 7 before_kick_off)");
  EXPECT_NE(c.server.addr.sin_port,
            protocol::make_endpoint("127.0.0.1", server.player_port()).addr.sin_port);

  std::vector<std::pair<int, Eigen::Vector2d>> seen;  // (time, position)
  std::vector<std::string> heard;
  int thinks = 0;
  bool errors_answered = false;
  while (auto m = c.receive()) {
    if (m->rfind("(hear", 0) == 0) heard.push_back(*m);
    if (m->rfind("(error", 0) == 0) errors_answered = true;
    if (m->rfind("(fullstate", 0) == 0) {
      const int t = std::stoi(m->substr(11));
      const auto pos = own_position(*m);
      ASSERT_TRUE(pos) << *m;
      seen.emplace_back(t, *pos);
    }
    if (*m == "(think)") {
      ++thinks;
      const int t = seen.empty() ? -1 : seen.back().first;
      if (t == 0) {
        c.send("(move -10 5)(fly)(done)");  // a bad command is answered, the rest obeyed
      } else if (t >= 3) {
        c.send("(dash 100)(done)");
      } else {
        c.send("(done)");
      }
    }
    if (m->find("time_over") != std::string::npos) break;
  }
  loop.join();
  EXPECT_EQ(rc, 0);
  EXPECT_TRUE(errors_answered);
  EXPECT_EQ(server.protocol_errors(), 1);
  ASSERT_GE(seen.size(), 20u);
  EXPECT_EQ(thinks, 25);  // one (think) per cycle 0..24; the run ends at 25
  // Moved before the kick-off.
  EXPECT_NEAR(seen[1].second.x(), -10.0, 1e-9);
  EXPECT_NEAR(seen[1].second.y(), 5.0, 1e-9);
  // Dashing from cycle 3 on, along the body direction 0 (+x): ~1 m a cycle.
  const Eigen::Vector2d last = seen.back().second;
  EXPECT_EQ(seen.back().first, 25);
  EXPECT_GT(last.x(), -10.0 + 15.0);
  EXPECT_NEAR(last.y(), 5.0, 1e-9);
  EXPECT_EQ(server.game().outcome()->name, "cycle_limit");
  ASSERT_FALSE(heard.empty());
  EXPECT_EQ(heard[0], "(hear 3 referee kick_off_l)");
}

}  // namespace
}  // namespace icp::sim

namespace icp::sim {
namespace {

TEST(UdpErrors, BadInputIsAnsweredAndCountedAndTheTrainerControlsTheGame) {
  protocol::ServerParams sp;
  sp.noise = false;
  const char* json = R"({"name": "t", "play_mode": "play_on", "ball": {"pos": [0, 0]},
    "teams": {"left": {"name": "Ours", "players": [{"unum": 4, "control": "external", "pos": [-5, 0]}]},
              "right": {"name": "Bots", "players": [{"unum": 1, "control": "bot", "pos": [40, 0]}]}}})";
  test_support::ServerThread run(test_support::test_options(1, 5000), sp, json);
  Server& server = run.server();

  Client c;
  c.server = protocol::make_endpoint("127.0.0.1", server.player_port());
  c.send("(dash 10)");
  EXPECT_EQ(c.receive(), "(error illegal_command_form)");
  c.server = protocol::make_endpoint("127.0.0.1", server.player_port());
  c.send("(init Bots (version 15))");
  EXPECT_EQ(c.receive(), "(error no_more_team_or_player_or_goalie)");
  c.server = protocol::make_endpoint("127.0.0.1", server.player_port());
  c.send("(init Ours (version 15))");
  EXPECT_EQ(c.receive(), "(init l 4 play_on)");

  Client t;
  t.server = protocol::make_endpoint("127.0.0.1", server.trainer_port());
  t.send("(init (version 15))");
  EXPECT_EQ(t.receive(), "(init ok)");
  t.send("(move (ball) 10 -5)(change_mode kick_in_r)(move (player Ours 4) 1 2)(teleport)");
  EXPECT_EQ(t.receive(), "(error unknown_command)");
  EXPECT_EQ(t.receive(), "(ok move)");
  EXPECT_EQ(t.receive(), "(ok change_mode)");
  EXPECT_EQ(t.receive(), "(ok move)");
  t.send("(look)");
  std::string look;
  for (int k = 0; k < 20 && look.rfind("(ok look", 0) != 0; ++k) look = t.receive().value_or("");
  EXPECT_NE(look.find("((b) 10 -5 0 0)"), std::string::npos) << look;
  EXPECT_NE(look.find("((p \"Ours\" 4) 1 2 0 0 0 0)"), std::string::npos) << look;
  // Garbage on the client's own port: answered, counted, the server goes on.
  c.send(std::string("\x01\x02(((", 5));
  bool error_seen = false;
  for (int k = 0; k < 20; ++k) {
    if (c.receive().value_or("") == "(error illegal_command_form)") {
      error_seen = true;
      break;
    }
  }
  EXPECT_TRUE(error_seen);
  EXPECT_EQ(server.protocol_errors(), 4);
  run.stop();
  EXPECT_EQ(server.game().outcome()->name, "interrupted");
  EXPECT_EQ(server.game().play_mode(), protocol::PlayMode::KickInR);
}

}  // namespace
}  // namespace icp::sim
