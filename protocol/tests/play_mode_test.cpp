// Play modes: rcssserver's names and numbers.
#include "icp/protocol/play_mode.hpp"

#include <gtest/gtest.h>

namespace icp::protocol {
namespace {

TEST(PlayModes, NamesRoundTrip) {
  for (int i = 0; i <= 21; ++i) {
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

}  // namespace
}  // namespace icp::protocol
