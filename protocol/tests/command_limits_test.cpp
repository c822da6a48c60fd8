// Command arguments outside rcssserver's ranges are refused before they reach
// the world; the edges of every range are accepted.
#include "icp/protocol/command_limits.hpp"

#include <gtest/gtest.h>

#include "icp/protocol/command_parser.hpp"

namespace icp::protocol {
namespace {

std::optional<std::string> player(const std::string& text) {
  const auto parsed = parse_player_message(text);
  EXPECT_TRUE(parsed.ok()) << text << ": " << parsed.detail;
  EXPECT_EQ(parsed.commands.size(), 1u) << text;
  return out_of_range(parsed.commands.at(0), ServerParams{});
}

std::optional<std::string> trainer(const std::string& text) {
  const auto parsed = parse_trainer_message(text);
  EXPECT_TRUE(parsed.ok()) << text << ": " << parsed.detail;
  EXPECT_EQ(parsed.commands.size(), 1u) << text;
  return out_of_range(parsed.commands.at(0), ServerParams{});
}

TEST(CommandLimits, PlayerArgumentsWithinTheirRangesAreAccepted) {
  for (const char* ok :
       {"(dash 100 180)", "(dash -100 -180)", "(turn 180)", "(turn -180)", "(kick 100 -180)",
        "(kick -100 180)", "(move -57.5 39)", "(move 57.5 -39)", "(move 0 0)", "(catch -180)",
        "(turn_neck 180)", "(turn_neck -180)", "(tackle 180)", "(tackle -180 on)",
        "(init T (version 19))", "(say hello)", "(change_view wide)"}) {
    EXPECT_EQ(player(ok), std::nullopt) << ok;
  }
}

TEST(CommandLimits, PlayerArgumentsOutsideTheirRangesAreRefusedAndNamed) {
  EXPECT_EQ(player("(move 1e308 -1)"), "move: x 1e+308 outside -57.5..57.5");
  EXPECT_EQ(player("(move 0 39.01)"), "move: y 39.01 outside -39..39");
  EXPECT_EQ(player("(dash 100.5)"), "dash: power 100.5 outside -100..100");
  EXPECT_EQ(player("(dash 50 -181)"), "dash: direction -181 outside -180..180");
  EXPECT_EQ(player("(turn 1e300)"), "turn: moment 1e+300 outside -180..180");
  EXPECT_EQ(player("(kick 101 0)"), "kick: power 101 outside -100..100");
  EXPECT_EQ(player("(kick 50 360)"), "kick: direction 360 outside -180..180");
  EXPECT_EQ(player("(catch 200)"), "catch: direction 200 outside -180..180");
  EXPECT_EQ(player("(turn_neck -1e9)"), "turn_neck: moment -1e+09 outside -180..180");
  EXPECT_EQ(player("(tackle 190)"), "tackle: direction 190 outside -180..180");
}

TEST(CommandLimits, TheRangesAreTheServersParameters) {
  ServerParams sp;
  sp.max_dash_power = 50.0;
  sp.pitch_margin = 0.0;
  EXPECT_TRUE(out_of_range(PlayerCommand{DashCmd{60.0, 0.0}}, sp));
  EXPECT_TRUE(out_of_range(PlayerCommand{MoveCmd{53.0, 0.0}}, sp));
  EXPECT_FALSE(out_of_range(PlayerCommand{MoveCmd{52.5, 34.0}}, sp));
}

TEST(CommandLimits, TrainerPositionsAndVelocitiesAreBounded) {
  for (const char* ok : {"(move (ball) 0 0)", "(move (ball) -57.5 39 0 3 0)",
                         "(move (ball) 0 0 90 -2.1 2.1)", "(move (player T 3) 57.5 -39 180 0.7 -0.7)",
                         "(move (player T 3) 1 2 -180)", "(look)", "(change_mode play_on)"}) {
    EXPECT_EQ(trainer(ok), std::nullopt) << ok;
  }
  EXPECT_EQ(trainer("(move (ball) 0 0 0 1e300 -1e300)"), "move: speed 1.41421e+300 outside 0..3");
  EXPECT_EQ(trainer("(move (ball) 58 0)"), "move: x 58 outside -57.5..57.5");
  EXPECT_EQ(trainer("(move (ball) 0 0 0 3 0.1)"), "move: speed 3.00167 outside 0..3");
  EXPECT_EQ(trainer("(move (player T 3) 0 -40)"), "move: y -40 outside -39..39");
  EXPECT_EQ(trainer("(move (player T 3) 0 0 270)"), "move: body 270 outside -180..180");
  EXPECT_EQ(trainer("(move (player T 3) 0 0 0 1.05 0.1)"), "move: speed 1.05475 outside 0..1.05");
}

}  // namespace
}  // namespace icp::protocol
