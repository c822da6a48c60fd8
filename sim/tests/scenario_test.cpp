// Scenario files: the shipped ones load, bad ones are refused with a clear
// message, bots behave, end conditions give their outcomes.
#include <gtest/gtest.h>

#include <cmath>

#include "icp/sim/bot.hpp"
#include "icp/sim/game.hpp"
#include "icp/sim/game_log.hpp"
#include "icp/sim/player_actions.hpp"

#ifndef ICP_SIM_SCENARIO_DIR
#error "ICP_SIM_SCENARIO_DIR must be defined"
#endif

namespace icp::sim {
namespace {

const std::string kDir = ICP_SIM_SCENARIO_DIR;

/// What parse_scenario says of `text` (as file x.json), or "no error".
std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "x.json");
  } catch (const ScenarioError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(Scenarios, ShippedScenariosLoad) {
  const Scenario dp = load_scenario(kDir + "/double_pass.json");
  EXPECT_EQ(dp.name, "double_pass");
  EXPECT_EQ(dp.start_mode, protocol::PlayMode::PlayOn);
  int external = 0;
  for (const auto& s : dp.slots) external += s.external ? 1 : 0;
  EXPECT_EQ(external, 2);
  EXPECT_EQ(load_scenario(kDir + "/direct_pass.json").name, "direct_pass");
  EXPECT_EQ(load_scenario(kDir + "/goal_shot.json").name, "goal_shot");
  EXPECT_EQ(load_scenario(kDir + "/bots_match.json").slots.size(), 22u);
}

TEST(Scenarios, BadFilesGiveClearErrors) {
  EXPECT_NE(error_of("{").find("x.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {}, "play_mode": "halftime"})").find("unknown play mode"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {"left": {"players": [{"unum": 12}]}}})").find("1..11"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {"left": {"players": [{"unum": 2, "bot": {"type": "fly"}}]}}})")
                .find("bot.type 'fly' unknown"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {"left": {"players": [{"unum": 2, "pos": [1]}]}}})")
                .find("pos must be [x, y]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {}, "params": {"ball_dekay": 1}})").find("ball_dekay"),
            std::string::npos);
  EXPECT_THROW(load_scenario("/nonexistent.json"), ScenarioError);
}

TEST(Scenarios, WhatTheFuzzerFoundIsAScenarioErrorNotAnotherException) {
  // tests/sim/test_fuzz_scenario.sh: each of these once escaped as a
  // nlohmann exception (uncaught: the server aborted) or wrapped an integer.
  const std::string team = R"({"teams": {"left": {"players": [)";
  EXPECT_NE(error_of(team + R"({"unum": 2, "body": -1e400}]}}})").find("x.json: not valid JSON"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"teams": {}, "name": 7})"), "x.json: name must be a string");
  EXPECT_EQ(error_of(R"({"teams": {}, "description": []})"),
            "x.json: description must be a string");
  EXPECT_EQ(error_of(team + R"({"unum": 2, "goalie": "yes"}]}}})"),
            "x.json: teams.left.players[0].goalie must be true or false");
  EXPECT_EQ(error_of(team + R"({"unum": 2, "control": 1}]}}})"),
            "x.json: teams.left.players[0].control must be a string");
  // 2^32 + 2 is not unum 2, 2^32 is not a cycle limit of 0.
  EXPECT_NE(error_of(team + R"({"unum": 4294967298}]}}})").find("unum must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {}, "cycle_limit": 4294967296})").find("cycle_limit"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {}, "auto_kick_off": 18446744073709551615})")
                .find("auto_kick_off"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"teams": {}, "end": [{"type": "goal", "min_cycle": -4294967295}]})")
                .find("min_cycle must be an integer"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"teams": {}, "end": [{"type": "controlled", "player": ["l", 4294967299]}]})")
          .find("player must be"),
      std::string::npos);
}

TEST(Scenarios, ARuleParameterOutOfItsRangeIsRefusedWithTheKeyAndTheReason) {
  auto params_error = [](const std::string& params) {
    return error_of(R"({"teams": {}, "params": )" + params + "}");
  };
  EXPECT_EQ(params_error(R"({"foul_detect_probability": 2})"),
            "params: foul_detect_probability must be within 0..1 (got 2)");
  EXPECT_EQ(params_error(R"({"offside_kick_margin": -1})"),
            "params: offside_kick_margin must be at least 0 (got -1)");
  EXPECT_EQ(params_error(R"({"use_offside": 3})"), "params: use_offside must be within 0..1 (got 3)");
  EXPECT_EQ(params_error(R"({"use_offside": false, "red_card_probability": 1})"), "no error");
}

TEST(Clients, ClaimFollowsTeamNamesAndScenarioOrder) {
  protocol::ServerParams sp;
  Game g(sp, load_scenario(kDir + "/double_pass.json"), 1);
  EXPECT_FALSE(g.claim("Opponents", false));  // the bot team has no external slot
  const auto a = g.claim("ICPGolog", false);
  const auto b = g.claim("ICPGolog", false);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(g.world().player(*a).unum, 2);
  EXPECT_EQ(g.world().player(*b).unum, 3);
  EXPECT_FALSE(g.claim("ICPGolog", false));
  EXPECT_EQ(g.team_name('l'), "ICPGolog");
  g.release(*a);
  EXPECT_FALSE(g.reclaim("ICPGolog", 3));
  EXPECT_EQ(g.reclaim("ICPGolog", 2), a);
}

// A huge but finite position or speed never reaches the physics: the
// scenario is refused where a trainer's move would be (the field and its
// margin, the top speeds, with the scenario's own parameters).
TEST(Scenarios, APositionOffTheFieldOrASpeedAboveTheTopIsRefused) {
  const std::string player = R"({"teams": {"left": {"players": [{"unum": 2, "control": "bot", )";
  EXPECT_EQ(error_of(R"({"teams": {}, "ball": {"pos": [1e308, 0]}})"),
            "x.json: ball.pos [1e+308, 0] is outside the field and its margin (57.5 x 39)");
  EXPECT_EQ(error_of(R"({"teams": {}, "ball": {"pos": [0, 0], "vel": [3.5, 0]}})"),
            "x.json: ball.vel [3.5, 0] is faster than 3");
  EXPECT_EQ(error_of(player + R"("pos": [-20, 40]}]}}})"),
            "x.json: teams.left player 2.pos [-20, 40] is outside the field and its margin (57.5 x 39)");
  EXPECT_EQ(error_of(player + R"("pos": [-20, 5], "vel": [2, 0]}]}}})"),
            "x.json: teams.left player 2.vel [2, 0] is faster than 1.05");
  EXPECT_EQ(error_of(player + R"("pos": [-57, 38]}]}}})"), "no error");
}

TEST(Bots, InterceptorReachesAPassAndEndsTheScenario) {
  // Direct pass scenario: kick the ball straight at the interceptor.
  protocol::ServerParams sp;
  sp.noise = false;
  Game g(sp, load_scenario(kDir + "/direct_pass.json"), 1);
  const auto p2 = g.claim("T", false);
  const auto p3 = g.claim("T", false);
  ASSERT_TRUE(p2 && p3);
  // Ball from (-19.4, 0) towards the opponent at (-15, 4): about 42 degrees.
  g.submit(*p2, protocol::KickCmd{60.0, 42.0});
  for (int k = 0; k < 100 && !g.outcome(); ++k) g.step();
  ASSERT_TRUE(g.outcome());
  EXPECT_EQ(g.outcome()->name, "intercepted");
}

TEST(Bots, GoalShotPastTheGoalieScores) {
  protocol::ServerParams sp;
  sp.noise = false;
  Game g(sp, load_scenario(kDir + "/goal_shot.json"), 1);
  const auto p9 = g.claim("T", false);
  ASSERT_TRUE(p9);
  // Aim at the far post side (52.5, -6) from (36.6, 6): away from the goalie.
  const double dir = protocol::rad2deg(std::atan2(-6.0 - 6.0, 52.5 - 36.6));
  g.submit(*p9, protocol::KickCmd{100.0, dir});
  for (int k = 0; k < 100 && !g.outcome(); ++k) g.step();
  ASSERT_TRUE(g.outcome());
  EXPECT_EQ(g.outcome()->name, "goal_l");
  EXPECT_EQ(g.referee().score()[0], 1);
}

TEST(Bots, DoublePassCompletesWhenPlayedWell) {
  // A scripted double pass: 2 passes to 3, runs past the opponent, 3 passes back.
  protocol::ServerParams sp;
  sp.noise = false;
  Game g(sp, load_scenario(kDir + "/double_pass.json"), 1);
  const auto p2 = g.claim("T", false);
  const auto p3 = g.claim("T", false);
  ASSERT_TRUE(p2 && p3);
  const Eigen::Vector2d run_to(-6.0, 6.0);
  bool passed_back = false;
  for (int k = 0; k < 200 && !g.outcome(); ++k) {
    const World& w = g.world();
    const PlayerState& a = w.player(*p2);
    const PlayerState& b = w.player(*p3);
    // A pass reaching `target` after about `cycles` cycles, whatever the ball's velocity.
    const auto kick_towards = [&](const PlayerState& p, const Eigen::Vector2d& target, int cycles) {
      const Eigen::Vector2d d = target - w.ball().pos;
      const double speed =
          d.norm() * (1.0 - sp.ball_decay) / (1.0 - std::pow(sp.ball_decay, cycles));
      const auto k = kick_for_velocity(sp, p, w.ball(), d.normalized() * speed);
      return k ? *k : protocol::KickCmd{0.0, 0.0};
    };
    if (k == 0) {
      g.submit(*p2, kick_towards(a, b.pos, 8));
    } else if (auto c = go_to_point(sp, a, run_to, 0.5)) {
      g.submit(*p2, *c);
    }
    if (k > 0 && !passed_back && is_kickable(sp, b, w.ball())) {
      g.submit(*p3, kick_towards(b, run_to, 12));
      passed_back = true;
    } else if (k > 0 && !passed_back) {
      const auto [point, cycles] = interception_point(sp, b, w.ball());
      (void)cycles;
      if (auto c = go_to_point(sp, b, point, 0.3)) g.submit(*p3, *c);
    }
    g.step();
  }
  ASSERT_TRUE(g.outcome());
  EXPECT_EQ(g.outcome()->name, "controlled") << "at cycle " << g.outcome()->cycle;
  // Two passes: 2 at cycle 0, then 3.
  ASSERT_EQ(g.kick_history().size(), 2u);
  EXPECT_EQ(g.kick_history()[0].cycle, 0);
  EXPECT_EQ(g.kick_history()[0].unum, 2);
  EXPECT_EQ(g.kick_history()[1].unum, 3);
  const std::string json = format_outcome(g, 1, "");
  EXPECT_NE(json.find("\"kicks\": ["), std::string::npos);
}

TEST(EndConditions, CycleLimitAndOutcomeJson) {
  protocol::ServerParams sp;
  Scenario s = load_scenario(kDir + "/double_pass.json");
  s.cycle_limit = 5;
  s.end.clear();
  Game g(sp, s, 9);
  for (int k = 0; k < 10 && !g.outcome(); ++k) g.step();
  ASSERT_TRUE(g.outcome());
  EXPECT_EQ(g.outcome()->name, "cycle_limit");
  EXPECT_EQ(g.outcome()->cycle, 5);
  const std::string json = format_outcome(g, 9, "x.rcg");
  EXPECT_EQ(json.rfind("{\n  \"scenario\": \"double_pass\",\n  \"seed\": 9,\n  \"outcome\": "
                       "\"cycle_limit\",\n  \"cycle\": 5,",
                       0),
            0u)
      << json;
}

}  // namespace
}  // namespace icp::sim

namespace icp::sim {
namespace {

TEST(Determinism, SameSeedSameShowLinesEveryCycleOtherSeedDiffers) {
  const Scenario s = load_scenario(kDir + "/bots_match.json");
  protocol::ServerParams sp;  // noise on
  Game a(sp, s, 11), b(sp, s, 11), c(sp, s, 12);
  bool differs = false;
  for (int k = 0; k < 300; ++k) {
    a.step();
    b.step();
    c.step();
    ASSERT_EQ(format_show(a), format_show(b)) << "cycle " << k;
    differs = differs || format_show(a) != format_show(c);
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace icp::sim
