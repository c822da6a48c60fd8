// Play modes: rcssserver's names and numbers.
#include "icp/protocol/play_mode.hpp"

#include <gtest/gtest.h>

namespace icp::protocol {
namespace {

TEST(PlayModes, NamesRoundTrip) {
  for (int i = 0; i <= 39; ++i) {
    const auto m = static_cast<PlayMode>(i);
    const auto name = play_mode_name(m);
    if (name.empty()) continue;
    EXPECT_EQ(parse_play_mode(name), m) << name;
  }
  EXPECT_EQ(play_mode_name(PlayMode::KickInR), "kick_in_r");
  EXPECT_EQ(static_cast<int>(PlayMode::GoalL), 14);
}

TEST(PlayModes, SidesAndRestarts) {
  EXPECT_EQ(play_mode_side(PlayMode::CornerKickL), 'l');
  EXPECT_EQ(play_mode_side(PlayMode::GoalR), 'r');
  EXPECT_EQ(play_mode_side(PlayMode::PlayOn), 0);
  EXPECT_TRUE(is_restart(PlayMode::FreeKickR));
  EXPECT_FALSE(is_restart(PlayMode::GoalL));
  EXPECT_FALSE(parse_play_mode("fly"));
  EXPECT_FALSE(parse_play_mode(""));
  EXPECT_EQ(goalie_catch_ball_name('r'), "goalie_catch_ball_r");
}

TEST(PlayModes, TheInfringementsHaveRcssserversNumbersAndTheOffendersSide) {
  // types.h of rcssserver 19 (the (pm N) of the game log).
  EXPECT_EQ(static_cast<int>(PlayMode::OffsideL), 17);
  EXPECT_EQ(static_cast<int>(PlayMode::FoulChargeR), 25);
  EXPECT_EQ(static_cast<int>(PlayMode::BackPassL), 32);
  EXPECT_EQ(static_cast<int>(PlayMode::FreeKickFaultR), 35);
  EXPECT_EQ(static_cast<int>(PlayMode::CatchFaultL), 36);
  EXPECT_EQ(static_cast<int>(PlayMode::IndFreeKickR), 39);
  EXPECT_EQ(play_mode_name(PlayMode::IndFreeKickL), "indirect_free_kick_l");
  EXPECT_EQ(parse_play_mode("offside_r"), PlayMode::OffsideR);
  EXPECT_EQ(offence_side(PlayMode::OffsideL), 'l');
  EXPECT_EQ(offence_side(PlayMode::CatchFaultR), 'r');
  EXPECT_EQ(offence_side(PlayMode::FreeKickL), 0);
  EXPECT_TRUE(is_restart(PlayMode::IndFreeKickR));
  EXPECT_EQ(play_mode_side(PlayMode::IndFreeKickR), 'r');
  EXPECT_FALSE(is_restart(PlayMode::FoulChargeL));
}

}  // namespace
}  // namespace icp::protocol
