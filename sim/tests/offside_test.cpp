// Offside as rcssserver 19 judges it (OffsideRef of referee.cpp).
#include <gtest/gtest.h>

#include "match_fixture.hpp"

namespace icp::sim {
namespace {

using protocol::KickCmd;
using protocol::PlayMode;
using test_support::Match;
using test_support::Spot;

// Left 9 passes from (10, 0); left 10 waits at (30, 5); the right team has
// its goalie at 50 and a defender at 20, so the line is the defender's x.
std::vector<Spot> attack(double defender_x = 20.0) {
  return {{'l', 9, 10.0, 0.0, 0.0},
          {'l', 10, 30.0, 5.0, 0.0},
          {'r', 1, 50.0, 0.0, 180.0, true},
          {'r', 2, defender_x, -10.0, 180.0}};
}

/// Left 9 plays the ball; a cycle later the ball is at left 10's feet and it kicks.
void pass_and_receive(Match& m, const Eigen::Vector2d& at = {30.5, 5.0}) {
  m.submit('l', 9, KickCmd{30.0, 0.0});
  m.step();
  m.game.trainer_move_ball(at, {0.0, 0.0});
  m.submit('l', 10, KickCmd{30.0, 0.0});
  m.step();
}

TEST(Offside, AReceiverBeyondTheSecondLastOpponentIsOffsideAtTheLine) {
  Match m(attack(), {10.5, 0.0});
  pass_and_receive(m);
  ASSERT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::OffsideL});
  // rcssserver's offside position: (the line, the receiver's y at the pass).
  EXPECT_NEAR(m.ball().x(), 20.0, 1e-9);
  EXPECT_NEAR(m.ball().y(), 5.0, 1e-9);
  EXPECT_NEAR(m.game.world().ball().vel.norm(), 0.0, 1e-12);
  // The offenders go back offside_kick_margin (9.15) behind the line.
  EXPECT_NEAR(m.player('l', 10).pos.x(), 20.0 - 9.15, 1e-9);
  // Nobody kicks during the pause; after 30 cycles the right team has its free kick.
  EXPECT_FALSE(m.game.referee().may_kick(m.game.world(), m('r', 2)));
  EXPECT_FALSE(m.game.referee().may_kick(m.game.world(), m('l', 9)));
  m.step(29);  // the pause is rcssserver's 30 cycles, the call's own included
  EXPECT_EQ(m.game.play_mode(), PlayMode::OffsideL);
  m.step();
  EXPECT_EQ(m.game.play_mode(), PlayMode::FreeKickR);
  EXPECT_NEAR(m.ball().x(), 20.0, 1e-9);
}

TEST(Offside, NobodyIsOffsideInTheOwnHalf) {
  // Every opponent is deeper than left 10, but the line never comes back
  // over the halfway line.
  Match m({{'l', 9, -30.0, 0.0, 0.0},
           {'l', 10, -5.0, 5.0, 0.0},
           {'r', 1, -20.0, 0.0, 180.0, true},
           {'r', 2, -10.0, -10.0, 180.0}},
          {-29.5, 0.0});
  m.submit('l', 9, KickCmd{30.0, 0.0});
  m.step();
  EXPECT_DOUBLE_EQ(m.game.referee().offside().line(), 0.0);
  EXPECT_FALSE(m.game.referee().offside().is_candidate(m('l', 10)));
  m.game.trainer_move_ball({-4.5, 5.0}, {0.0, 0.0});
  m.submit('l', 10, KickCmd{30.0, 0.0});
  m.step();
  EXPECT_TRUE(m.calls.empty());
}

TEST(Offside, TheLineIsTheBallWhenItIsAheadOfTheSecondLastOpponent) {
  Match m({{'l', 9, 29.5, 0.0, 0.0},
           {'l', 10, 29.0, 5.0, 0.0},
           {'l', 11, 31.0, -5.0, 0.0},
           {'r', 1, 50.0, 0.0, 180.0, true},
           {'r', 2, 20.0, -10.0, 180.0}},
          {30.0, 0.0});
  m.submit('l', 9, KickCmd{10.0, 0.0});
  m.step();
  EXPECT_DOUBLE_EQ(m.game.referee().offside().line(), 30.0);
  EXPECT_FALSE(m.game.referee().offside().is_candidate(m('l', 10)));
  EXPECT_TRUE(m.game.referee().offside().is_candidate(m('l', 11)));
}

TEST(Offside, UseOffsideOffCallsNone) {
  protocol::ServerParams sp = test_support::exact_params();
  sp.use_offside = false;
  Match m(attack(), {10.5, 0.0}, sp);
  pass_and_receive(m);
  EXPECT_TRUE(m.calls.empty());
  EXPECT_EQ(m.game.play_mode(), PlayMode::PlayOn);
}

TEST(Offside, AKickInSetsNoOffside) {
  Match m(attack(), {10.0, 34.0}, test_support::exact_params(), "kick_in_l");
  m.player('l', 9).pos = {10.0, 33.4};
  m.player('l', 9).body = -90.0;
  pass_and_receive(m);
  EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::PlayOn});
}

TEST(Offside, TwoKicksInOneCycleCancelTheMarks) {
  std::vector<Spot> spots = attack(11.2);
  spots[3].y = 0.0;  // the defender at (11.2, 0) plays the ball in the same cycle
  Match m(spots, {10.5, 0.0});
  m.submit('r', 2, KickCmd{30.0, 0.0});
  pass_and_receive(m);
  EXPECT_TRUE(m.calls.empty());
}

TEST(Offside, AFailedKickWithinTheActiveAreaIsOffside) {
  // offside_active_area_size 2.5: left 10 misses a ball 2 m away (out of
  // its kickable 1.085 m): offside; 3 m away: not.
  {
    Match m(attack(), {10.5, 0.0});
    pass_and_receive(m, {32.0, 5.0});
    EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::OffsideL});
  }
  {
    Match m(attack(), {10.5, 0.0});
    pass_and_receive(m, {33.0, 5.0});
    EXPECT_TRUE(m.calls.empty());
  }
}

TEST(Offside, TheRightTeamsOffsideIsAFreeKickLeft) {
  Match m({{'r', 9, -10.0, 0.0, 180.0},
           {'r', 10, -30.0, -5.0, 180.0},
           {'l', 1, -50.0, 0.0, 0.0, true},
           {'l', 2, -20.0, 10.0, 0.0}},
          {-10.5, 0.0});
  m.submit('r', 9, KickCmd{30.0, 0.0});
  m.step();
  m.game.trainer_move_ball({-30.5, -5.0}, {0.0, 0.0});
  m.submit('r', 10, KickCmd{30.0, 0.0});
  m.step();
  EXPECT_NEAR(m.player('r', 10).pos.x(), -20.0 + 9.15, 1e-9);
  m.step(30);
  EXPECT_EQ(m.modes(), (std::vector<PlayMode>{PlayMode::OffsideR, PlayMode::FreeKickL}));
  EXPECT_NEAR(m.ball().x(), -20.0, 1e-9);
  EXPECT_NEAR(m.ball().y(), -5.0, 1e-9);
}

}  // namespace
}  // namespace icp::sim
