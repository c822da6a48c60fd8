// No command moves the world outside its ranges, and a world that is no
// longer finite ends the run (issue 17 item 1): the numbers of the issue,
// `(move 1e308 -1)` before the kick-off and the trainer's
// `(move (ball) 0 0 0 1e300 -1e300)`, are refused and the world stays finite.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "icp/sim/server.hpp"
#include "icp/sim/world_check.hpp"
#include "server_thread.hpp"
#include "udp_test_client.hpp"

namespace icp::sim {
namespace {

using test_support::Client;

TEST(CommandBounds, HugeMovesOfAPlayerAndTheTrainerAreRefusedAndTheWorldStaysFinite) {
  protocol::ServerParams sp;
  sp.noise = false;
  const char* json = R"({"name": "t", "play_mode": "before_kick_off", "ball": {"pos": [0, 0]},
    "teams": {"left": {"name": null, "players": [{"unum": 4, "control": "external", "pos": [-5, 0]}]},
              "right": {"name": "Bots", "players": [{"unum": 1, "control": "bot", "pos": [40, 0]}]}}})";
  test_support::ServerThread run(test_support::test_options(1, 5000), sp, json);
  Server& server = run.server();

  Client c;
  c.server = protocol::make_endpoint("127.0.0.1", server.player_port());
  c.send("(init Ours (version 15))");
  ASSERT_EQ(c.receive(), "(init l 4 before_kick_off)");
  ASSERT_TRUE(c.receive_starting("(think)"));
  c.send("(move 1e308 -1)(done)");
  EXPECT_EQ(c.receive_starting("(error"), "(error illegal_command_form)");
  ASSERT_TRUE(c.receive_starting("(think)"));
  c.send("(move -10 3)(done)");  // a move within the field still works
  ASSERT_TRUE(c.receive_starting("(think)"));

  Client t;
  t.server = protocol::make_endpoint("127.0.0.1", server.trainer_port());
  t.send("(move (ball) 0 0 0 1e300 -1e300)");
  EXPECT_EQ(t.receive(), "(error illegal_command_form)");
  t.send("(move (player Ours 4) 0 -1e39 0 0 0)(move (ball) 1 2 0 0.5 0)");
  EXPECT_EQ(t.receive(), "(error illegal_command_form)");
  EXPECT_EQ(t.receive(), "(ok move)");
  c.send("(done)");
  ASSERT_TRUE(c.receive_starting("(think)"));
  c.send("(done)");
  ASSERT_TRUE(c.receive_starting("(think)"));
  t.send("(look)");
  const auto look = t.receive_starting("(ok look");
  ASSERT_TRUE(look);
  EXPECT_NE(look->find("((p \"Ours\" 4) -10 3 "), std::string::npos) << *look;
  run.stop();
  EXPECT_EQ(non_finite_state(server.game().world()), std::nullopt);
  EXPECT_EQ(server.game().outcome()->name, "interrupted");
  EXPECT_EQ(server.protocol_errors(), 3);
}

const char* kRunaway = R"({"name": "runaway", "play_mode": "play_on", "cycle_limit": 20,
  "ball": {"pos": [0, 0], "vel": [1, 0]}, "params": {"ball_decay": 1e300},
  "teams": {"left": {"name": "Bots", "players": [{"unum": 1, "control": "bot", "pos": [-40, 0]}]}}})";

TEST(WorldCheck, AWorldThatIsNoLongerFiniteEndsTheGameBeforeBox2DStepsIt) {
  Scenario s = parse_scenario(kRunaway, "runaway");
  protocol::ServerParams sp;
  sp.noise = false;
  apply_param_overrides(s, sp);
  Game game(sp, s, 1);
  game.step();  // the ball's speed becomes 1e300: beyond Box2D's float
  ASSERT_TRUE(game.outcome());
  EXPECT_EQ(game.outcome()->name, "non_finite");
  EXPECT_EQ(game.outcome()->cycle, 1);
  EXPECT_EQ(game.failure(), "ball velocity (1e+300, 0)");
  game.step();  // an ended game does not step again
  EXPECT_EQ(game.time(), 1);
}

TEST(WorldCheck, TheServerEndsARunThatIsNoLongerFiniteWithAnOutcomeAndExitCode3) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("icp_world_check_" + std::to_string(::getpid()));
  ServerOptions opt;
  opt.player_port = 0;
  opt.trainer_port = 0;
  opt.sync = true;
  opt.quiet = true;
  opt.log_dir = dir.string();
  Scenario s = parse_scenario(kRunaway, "runaway");
  protocol::ServerParams sp;
  apply_param_overrides(s, sp);
  Server server(opt, sp, s);
  std::atomic<bool> stop{false};
  EXPECT_EQ(server.run(stop), 3);
  std::ifstream in(dir / "runaway-1.json");
  const std::string outcome((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(outcome.find("\"outcome\": \"non_finite\""), std::string::npos) << outcome;
  EXPECT_NE(outcome.find("\"failure\": \"ball velocity"), std::string::npos) << outcome;
  std::ifstream log(dir / "runaway-1.rcg");
  const std::string rcg((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(rcg.find("(show 1 "), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace icp::sim
