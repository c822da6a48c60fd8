// The goalie's catch as rcssserver 19 judges it (CatchRef of referee.cpp,
// Player::goalieCatch): the catch ban, the catch outside the penalty area,
// the back pass and the indirect free kick that follows it.
#include <gtest/gtest.h>

#include "match_fixture.hpp"

namespace icp::sim {
namespace {

using protocol::CatchCmd;
using protocol::KickCmd;
using protocol::PlayMode;
using test_support::Match;
using test_support::Spot;

TEST(CatchRules, ACatchOutsideThePenaltyAreaIsACatchFaultThenAFreeKickForTheOthers) {
  Match m({{'l', 1, -30.0, 0.0, 0.0, true}, {'r', 9, 0.0, 0.0, 180.0}}, {-29.0, 0.0});
  m.submit('l', 1, CatchCmd{0.0});
  m.step();
  ASSERT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::CatchFaultL});
  EXPECT_FALSE(m.game.referee().ball_catcher());
  EXPECT_NEAR(m.ball().x(), -29.0, 1e-6);
  m.step(29);
  EXPECT_EQ(m.game.play_mode(), PlayMode::CatchFaultL);
  m.step();
  EXPECT_EQ(m.modes(), (std::vector<PlayMode>{PlayMode::CatchFaultL, PlayMode::FreeKickR}));
}

TEST(CatchRules, EveryCatchTriedBansTheNextForCatchBanCycles) {
  // The first catch misses (the ball is 3 m away), yet bans catching for
  // catch_ban_cycle (5) cycles: the ball in reach at once is not caught
  // until the ban is over.
  Match m({{'l', 1, -45.0, 0.0, 0.0, true}, {'r', 9, 0.0, 0.0, 180.0}}, {-42.0, 0.0});
  m.submit('l', 1, CatchCmd{0.0});
  m.step();
  EXPECT_EQ(m.player('l', 1).catch_ban, 4);
  for (int k = 0; k < 4; ++k) {
    m.game.trainer_move_ball({-44.0, 0.0}, {0.0, 0.0});
    m.submit('l', 1, CatchCmd{0.0});
    m.step();
    EXPECT_EQ(m.game.play_mode(), PlayMode::PlayOn) << k;
  }
  m.game.trainer_move_ball({-44.0, 0.0}, {0.0, 0.0});
  m.submit('l', 1, CatchCmd{0.0});
  m.step();
  EXPECT_EQ(m.game.play_mode(), PlayMode::FreeKickL);
  EXPECT_EQ(m.messages(), std::vector<std::string>{"goalie_catch_ball_l"});
}

std::vector<Spot> defence() {
  return {{'l', 1, -50.0, 0.0, 0.0, true},
          {'l', 2, -40.0, 0.0, 180.0},
          {'r', 9, -20.0, 10.0, 180.0}};
}

/// `kicker` kicks; the next cycle the ball is in the goalie's hands' reach.
void kick_then_catch(Match& m, char side, int unum) {
  const PlayerState& k = m.player(side, unum);
  m.game.trainer_move_ball(k.pos + Eigen::Vector2d(k.side == 'l' ? -0.6 : 0.6, 0.0), {0.0, 0.0});
  m.submit(side, unum, KickCmd{20.0, 0.0});
  m.step();
  m.game.trainer_move_ball({-49.2, 0.0}, {0.0, 0.0});
  m.submit('l', 1, CatchCmd{0.0});
  m.step();
}

TEST(CatchRules, CatchingATeammatesKickIsABackPassThenAnIndirectFreeKick) {
  Match m(defence(), {0.0, 0.0});
  kick_then_catch(m, 'l', 2);
  ASSERT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::BackPassL});
  EXPECT_FALSE(m.game.referee().ball_catcher());
  EXPECT_NE(m.player('l', 2).flags & kStateBackPass, 0u);
  // rcssserver's callBackPass: the ball out of the goal area, where it was.
  EXPECT_NEAR(m.ball().x(), -52.5 + 5.5, 1e-6);
  EXPECT_NEAR(m.ball().y(), 0.0, 1e-9);
  m.step(30);
  EXPECT_EQ(m.modes(), (std::vector<PlayMode>{PlayMode::BackPassL, PlayMode::IndFreeKickR}));
  EXPECT_EQ(m.game.play_mode(), PlayMode::IndFreeKickR);
  // The defenders were cleared from the ball, but may stand on their goal line.
  EXPECT_GE((m.player('l', 2).pos - m.ball()).norm(), 5.5);
}

TEST(CatchRules, AGoalStraightFromAnIndirectFreeKickDoesNotCount) {
  Match m(defence(), {0.0, 0.0});
  kick_then_catch(m, 'l', 2);
  m.step(30);
  ASSERT_EQ(m.game.play_mode(), PlayMode::IndFreeKickR);
  // Right 9 shoots from the free kick into the empty goal.
  m.game.trainer_move_player('l', 1, {-52.0, 30.0}, 0.0, Eigen::Vector2d::Zero());
  m.game.trainer_move_player('l', 2, {-30.0, 30.0}, 0.0, Eigen::Vector2d::Zero());
  m.game.trainer_move_player('r', 9, m.ball() + Eigen::Vector2d(0.6, 0.0), 180.0,
                             Eigen::Vector2d::Zero());
  m.calls.clear();
  m.submit('r', 9, KickCmd{100.0, 0.0});
  m.step(6);
  EXPECT_EQ(m.game.referee().score()[1], 0);
  EXPECT_EQ(m.modes(), (std::vector<PlayMode>{PlayMode::PlayOn, PlayMode::GoalKickL}));
}

TEST(CatchRules, CatchingAnOpponentsKickIsTheGoaliesFreeKick) {
  Match m(defence(), {0.0, 0.0});
  kick_then_catch(m, 'r', 9);
  EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::FreeKickL});
  EXPECT_EQ(m.messages(), std::vector<std::string>{"goalie_catch_ball_l"});
  EXPECT_TRUE(m.game.referee().ball_catcher());
}

TEST(CatchRules, BackPassesOffLetTheGoalieCatchATeammatesKick) {
  protocol::ServerParams sp = test_support::exact_params();
  sp.back_passes = false;
  Match m(defence(), {0.0, 0.0}, sp);
  kick_then_catch(m, 'l', 2);
  EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::FreeKickL});
}

}  // namespace
}  // namespace icp::sim
