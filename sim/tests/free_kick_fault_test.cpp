// Free-kick faults as rcssserver 19 judges them (FreeKickRef of referee.cpp):
// the restart's kicker touching the ball again, after a dash, before any
// other player has.
#include <gtest/gtest.h>

#include "match_fixture.hpp"

namespace icp::sim {
namespace {

using protocol::DashCmd;
using protocol::KickCmd;
using protocol::PlayMode;
using test_support::Match;
using test_support::Spot;

std::vector<Spot> takers() {
  return {{'l', 9, 0.0, 0.0, 0.0}, {'l', 10, 0.0, 10.0, 0.0}, {'r', 2, 30.0, -20.0, 180.0}};
}

/// Left 9 takes the free kick; `between` runs before its second touch.
template <typename F>
void take_and_touch_again(Match& m, F between) {
  m.submit('l', 9, KickCmd{20.0, 0.0});
  m.step();
  between(m);
  m.game.trainer_move_ball(m.player('l', 9).pos + Eigen::Vector2d(0.6, 0.0), {0.0, 0.0});
  m.submit('l', 9, KickCmd{20.0, 0.0});
  m.step();
}

void dash(Match& m) {
  m.submit('l', 9, DashCmd{50.0, 0.0});
  m.step();
}

TEST(FreeKickFault, TheKickerDribblingOnIsAFaultAndTheOthersFreeKick) {
  Match m(takers(), {0.6, 0.0}, test_support::exact_params(), "free_kick_l");
  take_and_touch_again(m, dash);
  ASSERT_EQ(m.modes(), (std::vector<PlayMode>{PlayMode::PlayOn, PlayMode::FreeKickFaultL}));
  EXPECT_NE(m.player('l', 9).flags & kStateFreeKickFault, 0u);
  const Eigen::Vector2d at = m.ball();
  EXPECT_NEAR(m.game.world().ball().vel.norm(), 0.0, 1e-12);
  EXPECT_FALSE(m.game.referee().may_kick(m.game.world(), m('l', 10)));
  m.step(30);
  EXPECT_EQ(m.game.play_mode(), PlayMode::FreeKickR);
  EXPECT_NEAR((m.ball() - at).norm(), 0.0, 1e-9);
  // The left team was cleared 9.15 m (plus its size) from the ball.
  EXPECT_GE((m.player('l', 9).pos - m.ball()).norm(), 9.15);
}

TEST(FreeKickFault, KickingAgainWithoutADashIsOneCompoundKick) {
  Match m(takers(), {0.6, 0.0}, test_support::exact_params(), "free_kick_l");
  take_and_touch_again(m, [](Match&) {});
  EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::PlayOn});
}

TEST(FreeKickFault, AnotherPlayersTouchReleasesTheKicker) {
  Match m(takers(), {0.6, 0.0}, test_support::exact_params(), "free_kick_l");
  take_and_touch_again(m, [](Match& mm) {
    mm.game.trainer_move_ball(mm.player('l', 10).pos + Eigen::Vector2d(0.6, 0.0), {0.0, 0.0});
    mm.submit('l', 10, KickCmd{20.0, 0.0});
    mm.step();
    dash(mm);
  });
  EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::PlayOn});
}

TEST(FreeKickFault, FreeKickFaultsOffLetTheKickerDribble) {
  protocol::ServerParams sp = test_support::exact_params();
  sp.free_kick_faults = false;
  Match m(takers(), {0.6, 0.0}, sp, "free_kick_l");
  take_and_touch_again(m, dash);
  EXPECT_EQ(m.modes(), std::vector<PlayMode>{PlayMode::PlayOn});
}

}  // namespace
}  // namespace icp::sim
