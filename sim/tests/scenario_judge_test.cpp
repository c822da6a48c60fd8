// A scenario's end conditions judged from a trainer's view (icp_trainer on
// rcssserver) end it as this server's Game would.
#include "icp/sim/scenario_judge.hpp"

#include <gtest/gtest.h>

namespace icp::sim {
namespace {

protocol::LookReply view(Eigen::Vector2d ball, std::vector<protocol::LookPlayer> players) {
  protocol::LookReply look;
  look.see_global = true;
  look.ball_pos = ball;
  look.players = std::move(players);
  return look;
}

protocol::LookPlayer at(const std::string& team, int unum, Eigen::Vector2d pos) {
  return protocol::LookPlayer{team, unum, false, pos, Eigen::Vector2d::Zero(), 0.0, 0.0};
}

TEST(ScenarioJudge, EndsTheDoublePassAsTheGameDoes) {
  const Scenario s = load_scenario(ICP_SIM_SCENARIO_DIR "/double_pass.json");
  ScenarioJudge judge(s, "ICP", "Opponents", 1.085);
  // 2 has the ball past x = -14, but 3 has not had it yet: not controlled.
  EXPECT_EQ(judge.seen(view({-13, 0}, {at("ICP", 2, {-13.5, 0}), at("ICP", 3, {-5, 0})}), 10),
            std::nullopt);
  EXPECT_EQ(judge.seen(view({-5, 0.5}, {at("ICP", 2, {-13, 0}), at("ICP", 3, {-5, 0})}), 20),
            std::nullopt);
  EXPECT_EQ(judge.seen(view({-12, 0}, {at("ICP", 2, {-12.5, 0}), at("ICP", 3, {-5, 0})}), 30),
            "controlled");
}

TEST(ScenarioJudge, GoalInterceptionAndCycleLimit) {
  const Scenario s = load_scenario(ICP_SIM_SCENARIO_DIR "/goal_shot.json");
  {
    ScenarioJudge judge(s, "ICP", "Opponents", 1.085);
    judge.heard("goal_l_1");
    EXPECT_EQ(judge.seen(view({53, 0}, {}), 12), "goal_l");
  }
  {
    ScenarioJudge judge(s, "ICP", "Opponents", 1.085);
    EXPECT_EQ(judge.seen(view({50, 1}, {at("Opponents", 1, {50.5, 1})}), 8), "intercepted");
  }
  {
    ScenarioJudge judge(s, "ICP", "Opponents", 1.085);
    judge.heard("goal_kick_r");
    EXPECT_EQ(judge.seen(view({47, 9}, {}), 20), "missed");
  }
  ScenarioJudge judge(s, "ICP", "Opponents", 1.085);
  EXPECT_EQ(judge.seen(view({30, 0}, {}), 99), std::nullopt);
  EXPECT_EQ(judge.seen(view({30, 0}, {}), 100), "cycle_limit");
}

}  // namespace
}  // namespace icp::sim
