// Referee: goals, kick-offs, out of bounds, restarts and clearance, halves.
#include <gtest/gtest.h>

#include "icp/sim/game.hpp"

namespace icp::sim {
namespace {

protocol::ServerParams exact() {
  protocol::ServerParams p;
  p.noise = false;
  return p;
}

/// A game from scenario JSON; the left 9 is external and claimed as "T".
struct Fixture {
  explicit Fixture(const std::string& json, protocol::ServerParams sp = exact())
      : game(sp, parse_scenario(json, "test"), 1) {
    if (auto p = game.claim("T", false)) striker = *p;
  }
  Game game;
  std::size_t striker = 0;
};

std::vector<protocol::PlayMode> modes(const std::vector<RefereeCall>& calls) {
  std::vector<protocol::PlayMode> out;
  for (const auto& c : calls) out.push_back(c.mode);
  return out;
}

const char* kTwoPlayers = R"({
  "play_mode": "play_on",
  "ball": {"pos": [BX, BY], "vel": [BVX, BVY]},
  "teams": {
    "left": {"name": "T", "players": [{"unum": 9, "control": "external", "pos": [PX, PY]}]},
    "right": {"name": "R", "players": [{"unum": 4, "control": "bot", "bot": {"type": "stand"},
                                        "pos": [RX, RY], "body": 180}]}
  }
})";

std::string scenario(double bx, double by, double bvx, double bvy, double px, double py,
                     double rx = 40.0, double ry = 30.0) {
  std::string s = kTwoPlayers;
  auto rep = [&](const std::string& key, double v) {
    s.replace(s.find(key), key.size(), std::to_string(v));
  };
  rep("BX", bx);
  rep("BY", by);
  rep("BVX", bvx);
  rep("BVY", bvy);
  rep("PX", px);
  rep("PY", py);
  rep("RX", rx);
  rep("RY", ry);
  return s;
}

TEST(Referee, BallOverTheRightGoalLineIsGoalLeftThenKickOffRight) {
  protocol::ServerParams sp = exact();
  sp.after_goal_cycles = 10;
  Fixture f(scenario(50.0, 1.0, 2.5, 0.0, 0.0, 0.0), sp);
  std::vector<RefereeCall> calls;
  for (int k = 0; k < 3; ++k) {
    f.game.step();
    for (auto& c : f.game.take_calls()) calls.push_back(c);
  }
  ASSERT_EQ(modes(calls), std::vector<protocol::PlayMode>{protocol::PlayMode::GoalL});
  EXPECT_EQ(calls[0].message, "goal_l_1");
  EXPECT_EQ(f.game.referee().score()[0], 1);
  EXPECT_EQ(f.game.referee().score()[1], 0);
  for (int k = 0; k < 12; ++k) {
    f.game.step();
    for (auto& c : f.game.take_calls()) calls.push_back(c);
  }
  EXPECT_EQ(modes(calls), (std::vector<protocol::PlayMode>{protocol::PlayMode::GoalL,
                                                           protocol::PlayMode::KickOffR}));
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::KickOffR);
  EXPECT_NEAR(f.game.world().ball().pos.norm(), 0.0, 1e-9);
}

TEST(Referee, BallIntoTheLeftGoalIsGoalRight) {
  Fixture f(scenario(-50.0, -2.0, -2.5, 0.0, 0.0, 0.0));
  for (int k = 0; k < 3; ++k) f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::GoalR);
  EXPECT_EQ(f.game.referee().score()[1], 1);
}

TEST(Referee, LeftKickOverTheTouchLineGivesKickInRightWhereItCrossed) {
  // Left 9 at (10, 31.5) kicks the ball from (10, 32) straight up (+y).
  Fixture f(scenario(10.0, 32.0, 0.0, 0.0, 10.0, 31.5));
  f.game.world().player(f.striker).body = 90.0;
  f.game.submit(f.striker, protocol::KickCmd{60.0, 0.0});
  std::vector<RefereeCall> calls;
  for (int k = 0; k < 4; ++k) {
    f.game.step();
    for (auto& c : f.game.take_calls()) calls.push_back(c);
  }
  ASSERT_EQ(modes(calls), std::vector<protocol::PlayMode>{protocol::PlayMode::KickInR});
  EXPECT_NEAR(f.game.world().ball().pos.x(), 10.0, 1e-6);
  EXPECT_NEAR(f.game.world().ball().pos.y(), 34.0, 1e-9);
  EXPECT_NEAR(f.game.world().ball().vel.norm(), 0.0, 1e-12);
}

TEST(Referee, ABallNobodyTouchedOutOverTheTouchLineIsDroppedWhereItIs) {
  // rcssserver's TouchRef: no last toucher, so no kick-in but a drop ball on
  // the pitch where the ball is (x = 1 after its cycle, not the crossing at
  // 0.5), and play goes on in the same cycle.
  Fixture f(scenario(0.0, 33.0, 1.0, 2.0, -20.0, 0.0));
  std::vector<RefereeCall> calls;
  for (int k = 0; k < 2; ++k) {
    f.game.step();
    for (auto& c : f.game.take_calls()) calls.push_back(c);
  }
  EXPECT_EQ(modes(calls), (std::vector<protocol::PlayMode>{protocol::PlayMode::DropBall,
                                                           protocol::PlayMode::PlayOn}));
  EXPECT_EQ(calls[0].time, calls[1].time);
  EXPECT_NEAR(f.game.world().ball().pos.y(), 34.0, 1e-9);
  EXPECT_NEAR(f.game.world().ball().pos.x(), 1.0, 1e-6);
}

TEST(Referee, AKickInIsTakenWhereTheBallIsBackOnTheTouchLine) {
  // rcssserver's awardKickIn(truncateToPitch(ball)): the left 9 played the
  // ball from (0, 33.5) at (1, 1) a cycle; it is out at (1, 34.5), so the
  // right team's kick-in is at (1, 34), not where it crossed (0.5, 34).
  Fixture f(scenario(0.0, 33.5, 0.0, 0.0, -3.0, 30.0));
  f.game.world().push_ball(f.striker, Eigen::Vector2d(1.0, 1.0));
  f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::KickInR);
  EXPECT_NEAR(f.game.world().ball().pos.x(), 1.0, 1e-6);
  EXPECT_NEAR(f.game.world().ball().pos.y(), 34.0, 1e-9);
}

TEST(Referee, AttackerOverTheGoalLineGivesGoalKick) {
  Fixture f(scenario(51.0, 20.0, 0.0, 0.0, 50.6, 20.0));
  f.game.submit(f.striker, protocol::KickCmd{50.0, 0.0});
  for (int k = 0; k < 3; ++k) f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::GoalKickR);
  EXPECT_NEAR(f.game.world().ball().pos.x(), 52.5 - 5.5, 1e-9);
  EXPECT_NEAR(f.game.world().ball().pos.y(), 18.32 / 2.0, 1e-9);
}

TEST(Referee, GoalKickClearsTheAreaAndPlayGoesOnWhenTheBallLeavesIt) {
  Fixture f(scenario(51.0, 20.0, 0.0, 0.0, 50.6, 20.0));
  f.game.submit(f.striker, protocol::KickCmd{50.0, 0.0});
  for (int k = 0; k < 3; ++k) f.game.step();
  ASSERT_EQ(f.game.play_mode(), protocol::PlayMode::GoalKickR);
  // The attacker was in the penalty area at (50.6, 20): rcssserver's
  // placePlayersForGoalkick moves it to the nearest edge of the area grown by
  // its size, here the side edge y = 20.16 + 0.3.
  EXPECT_NEAR(f.game.world().player(f.striker).pos.x(), 50.6, 1e-6);
  EXPECT_NEAR(f.game.world().player(f.striker).pos.y(), 40.32 / 2.0 + 0.3, 1e-6);
  // The right bot takes the goal kick: it clears towards the left goal.
  const Eigen::Vector2d ball = f.game.world().ball().pos;
  ASSERT_TRUE(f.game.trainer_move_player('r', 4, ball + Eigen::Vector2d(0.5, 0.0), 180.0, {}));
  std::vector<protocol::PlayMode> seen;
  for (int k = 0; k < 10; ++k) {
    f.game.step();
    seen.push_back(f.game.play_mode());
  }
  // Still a goal kick while the ball rolls inside the area (from x = 47 to 36).
  EXPECT_EQ(seen[0], protocol::PlayMode::GoalKickR);
  EXPECT_EQ(seen.back(), protocol::PlayMode::PlayOn);
  EXPECT_LT(f.game.world().ball().pos.x(), 36.0);
}

TEST(Referee, DefenderOverItsGoalLineGivesCornerKick) {
  // The left 9 kicks the ball over its own goal line: corner for the right.
  Fixture f(scenario(-51.0, -20.0, 0.0, 0.0, -50.6, -20.0));
  f.game.world().player(f.striker).body = 180.0;
  f.game.submit(f.striker, protocol::KickCmd{50.0, 0.0});
  for (int k = 0; k < 3; ++k) f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::CornerKickR);
  EXPECT_NEAR(f.game.world().ball().pos.x(), -52.5 + 1.0, 1e-9);
  EXPECT_NEAR(f.game.world().ball().pos.y(), -34.0 + 1.0, 1e-9);
}

TEST(Referee, OpponentsAreKeptNineFifteenAwayAtARestart) {
  // Right 4 stands 2 m from where the ball goes out; after the kick-in for
  // the left team it must be at least 9.15 m from the ball.
  Fixture f(scenario(0.0, 33.5, 0.0, 1.0, -20.0, 0.0, 1.0, 32.0));
  f.game.world().push_ball(*f.game.find_player('r', 4), Eigen::Vector2d::Zero());  // touched last
  f.game.step();
  f.game.step();
  ASSERT_EQ(f.game.play_mode(), protocol::PlayMode::KickInL);
  const PlayerState* r4 = nullptr;
  for (const auto& p : f.game.world().players()) {
    if (p.side == 'r') r4 = &p;
  }
  ASSERT_NE(r4, nullptr);
  EXPECT_GE((r4->pos - f.game.world().ball().pos).norm(), 9.15);
}

TEST(Referee, TheSideWithTheRestartKicksAndPlayGoesOn) {
  Fixture f(scenario(0.0, 33.5, 0.0, 1.0, 0.0, 30.0));
  f.game.world().push_ball(*f.game.find_player('r', 4), Eigen::Vector2d::Zero());  // touched last
  f.game.step();
  f.game.step();
  ASSERT_EQ(f.game.play_mode(), protocol::PlayMode::KickInL);
  f.game.world().place_player(f.striker, {0.0, 33.3});
  f.game.world().player(f.striker).body = -90.0;
  f.game.submit(f.striker, protocol::KickCmd{50.0, 0.0});
  f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::PlayOn);
  EXPECT_LT(f.game.world().ball().pos.y(), 34.0);
}

TEST(Referee, NoKickBeforeKickOffAndTrainerStartGivesKickOffLeft) {
  std::string s = scenario(0.0, 0.0, 0.0, 0.0, -0.5, 0.0);
  s.replace(s.find("play_on"), 7, "before_kick_off");
  Fixture f(s);
  f.game.submit(f.striker, protocol::KickCmd{100.0, 0.0});
  f.game.step();
  EXPECT_NEAR(f.game.world().ball().pos.norm(), 0.0, 1e-12);
  f.game.trainer_start();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::KickOffL);
  f.game.submit(f.striker, protocol::KickCmd{100.0, 0.0});
  f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::PlayOn);
  EXPECT_GT(f.game.world().ball().pos.x(), 1.0);
}

TEST(Referee, MoveWorksOnlyBeforeKickOffInOwnCoordinates) {
  std::string s = scenario(0.0, 0.0, 0.0, 0.0, -5.0, 0.0);
  s.replace(s.find("play_on"), 7, "before_kick_off");
  Fixture f(s);
  f.game.submit(f.striker, protocol::MoveCmd{-10.0, 3.0});
  f.game.step();
  EXPECT_NEAR(f.game.world().player(f.striker).pos.x(), -10.0, 1e-9);
  EXPECT_NEAR(f.game.world().player(f.striker).pos.y(), 3.0, 1e-9);
  f.game.trainer_change_mode(protocol::PlayMode::PlayOn);
  f.game.submit(f.striker, protocol::MoveCmd{-20.0, 3.0});
  f.game.step();
  EXPECT_NEAR(f.game.world().player(f.striker).pos.x(), -10.0, 1e-9);
}

TEST(Referee, HalvesEndWithFirstHalfOverAndTimeOver) {
  protocol::ServerParams sp = exact();
  sp.half_time_cycles = 20;
  sp.after_goal_cycles = 5;
  Fixture f(scenario(0.0, 0.0, 0.0, 0.0, -5.0, 0.0), sp);
  std::vector<protocol::PlayMode> seen;
  for (int k = 0; k < 45 && !f.game.outcome(); ++k) {
    f.game.step();
    for (auto& c : f.game.take_calls()) seen.push_back(c.mode);
  }
  EXPECT_EQ(seen, (std::vector<protocol::PlayMode>{protocol::PlayMode::FirstHalfOver,
                                                   protocol::PlayMode::KickOffR,
                                                   protocol::PlayMode::TimeOver}));
  ASSERT_TRUE(f.game.outcome());
  EXPECT_EQ(f.game.outcome()->name, "time_over");
  EXPECT_EQ(f.game.outcome()->cycle, 40);
}

TEST(Tackle, HitsABallInReachAndFreezesTheTackler) {
  // Left 9 at (0, 0) facing +x, the ball 1.5 m ahead: fail probability
  // (1.5 / 2)^6 = 0.178, success; accel 100 * 0.027 * (1 - 0) = 2.7 forward.
  Fixture f(scenario(1.5, 0.0, 0.0, 0.0, 0.0, 0.0));
  f.game.submit(f.striker, protocol::TackleCmd{0.0, false});
  f.game.step();
  EXPECT_NEAR(f.game.world().ball().pos.x(), 1.5 + 2.7, 1e-6);
  EXPECT_EQ(f.game.world().player(f.striker).counts.tackle, 1);
  EXPECT_EQ(f.game.world().player(f.striker).tackle_cycles, 9);
  // Frozen: dashes do nothing for the rest of tackle_cycles.
  for (int k = 0; k < 9; ++k) {
    f.game.submit(f.striker, protocol::DashCmd{100.0, 0.0});
    f.game.step();
  }
  EXPECT_NEAR(f.game.world().player(f.striker).pos.x(), 0.0, 1e-9);
  EXPECT_EQ(f.game.world().player(f.striker).counts.dash, 0);
  f.game.submit(f.striker, protocol::DashCmd{100.0, 0.0});
  f.game.step();
  EXPECT_EQ(f.game.world().player(f.striker).counts.dash, 1);
}

TEST(Tackle, BehindOrOutOfReachFails) {
  Fixture f(scenario(-1.0, 0.0, 0.0, 0.0, 0.0, 0.0));  // behind: tackle_back_dist 0
  f.game.submit(f.striker, protocol::TackleCmd{0.0, false});
  f.game.step();
  EXPECT_NEAR(f.game.world().ball().pos.x(), -1.0, 1e-9);
  EXPECT_NE(f.game.world().player(f.striker).flags & kStateTackleFault, 0u);
  Fixture g(scenario(1.9, 0.0, 0.0, 0.0, 0.0, 0.0));  // (1.9/2)^6 = 0.735: fails with noise off
  g.game.submit(g.striker, protocol::TackleCmd{0.0, false});
  g.game.step();
  EXPECT_NEAR(g.game.world().ball().pos.x(), 1.9, 1e-9);
}

TEST(Say, MessagesUpToTenCharactersAreHeardAndCounted) {
  Fixture f(scenario(0.0, 0.0, 0.0, 0.0, -5.0, 0.0));
  f.game.submit(f.striker, protocol::SayCmd{"pass_now"});
  f.game.submit(f.striker, protocol::SayCmd{"much_too_long_message"});
  f.game.submit(f.striker, protocol::TurnNeckCmd{120.0});
  f.game.step();
  ASSERT_EQ(f.game.said().size(), 1u);
  EXPECT_EQ(f.game.said()[0].message, "pass_now");
  EXPECT_EQ(f.game.said()[0].speaker, f.striker);
  EXPECT_EQ(f.game.world().player(f.striker).counts.say, 1);
  EXPECT_DOUBLE_EQ(f.game.world().player(f.striker).neck, 90.0);  // clamped to maxneckang
  f.game.step();
  EXPECT_TRUE(f.game.said().empty());
}

TEST(Referee, GoalieCatchGivesGoalieFreeKick) {
  const char* json = R"({
    "play_mode": "play_on",
    "ball": {"pos": [-45.0, 0.0], "vel": [-1.0, 0.0]},
    "teams": {"left": {"name": "T", "players": [
      {"unum": 1, "goalie": true, "control": "external", "pos": [-47.0, 0.0], "body": 0}]}}
  })";
  Fixture f(json);
  f.game.step();  // ball at -46, vel -0.94
  f.game.submit(f.striker, protocol::CatchCmd{0.0});
  f.game.step();
  EXPECT_EQ(f.game.play_mode(), protocol::PlayMode::FreeKickL);
  ASSERT_TRUE(f.game.referee().ball_catcher());
  EXPECT_EQ(f.game.world().player(f.striker).counts.catch_, 1);
}

}  // namespace
}  // namespace icp::sim
