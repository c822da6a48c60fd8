// Trainer commands: every one round-trips; bad input gives rcssserver's errors.
#include <gtest/gtest.h>

#include <set>
#include <variant>

#include "icp/protocol/command_parser.hpp"
#include "icp/protocol/command_printer.hpp"

namespace icp::protocol {
namespace {

TEST(TrainerCommands, EveryCommandRoundTrips) {
  const std::vector<TrainerCommand> all = {
      TrainerInitCmd{15.0},
      TrainerMoveBallCmd{1.5, -2.0, {}, {}, {}},
      TrainerMoveBallCmd{1.5, -2.0, 30.0, {}, {}},
      TrainerMoveBallCmd{1.5, -2.0, 0.0, 0.5, 0.25},
      TrainerMovePlayerCmd{"ICP", 2, -30.0, -3.0, {}, {}, {}},
      TrainerMovePlayerCmd{"ICP", 2, -30.0, -3.0, 90.0, {}, {}},
      TrainerMovePlayerCmd{"ICP", 2, -30.0, -3.0, 90.0, 0.5, -0.5},
      TrainerChangeModeCmd{PlayMode::KickInR},
      TrainerStartCmd{},
      TrainerLookCmd{},
      TrainerRecoverCmd{},
      TrainerDoneCmd{},
      TrainerByeCmd{},
      TrainerEarCmd{true},
      TrainerEyeCmd{false}};
  // Every alternative is in the list: a new command fails here until it is.
  std::set<std::size_t> alternatives;
  for (const TrainerCommand& c : all) alternatives.insert(c.index());
  EXPECT_EQ(alternatives.size(), std::variant_size_v<TrainerCommand>);
  for (const TrainerCommand& c : all) {
    const std::string text = format_command(c);
    const auto parsed = parse_trainer_message(text);
    ASSERT_TRUE(parsed.ok()) << text << ": " << parsed.detail;
    ASSERT_EQ(parsed.commands.size(), 1u) << text;
    EXPECT_EQ(parsed.commands[0], c) << text;
  }
  EXPECT_EQ(parse_trainer_message("(change_mode fly)").error, "illegal_mode");
  EXPECT_EQ(parse_trainer_message("(move (goal) 1 2)").error, "illegal_object_form");
  EXPECT_EQ(parse_trainer_message("(start now)").error, "illegal_command_form");
}

// rcssserver's coach parser (Coach::parse_move) takes X Y [DIR [VX VY]] for the
// ball and refuses 4 numbers; a trainer script must mean the same on both servers.
TEST(TrainerCommands, BallMoveTakesRcssserversForm) {
  const auto with_velocity = parse_trainer_message("(move (ball) 1 2 45 0.5 0.25)");
  ASSERT_TRUE(with_velocity.ok()) << with_velocity.detail;
  EXPECT_EQ(with_velocity.commands.at(0),
            TrainerCommand{(TrainerMoveBallCmd{1.0, 2.0, 45.0, 0.5, 0.25})});
  const auto with_dir = parse_trainer_message("(move (ball) 1 2 45)");
  ASSERT_TRUE(with_dir.ok()) << with_dir.detail;
  EXPECT_EQ(with_dir.commands.at(0), TrainerCommand{(TrainerMoveBallCmd{1.0, 2.0, 45.0, {}, {}})});
  // Our old velocity form X Y VX VY is rcssserver's illegal_command_form.
  EXPECT_EQ(parse_trainer_message("(move (ball) 1 2 0.5 0.25)").error, "illegal_command_form");
  EXPECT_EQ(parse_trainer_message("(move (ball) 1 2 0 0.5 0.25 7)").error,
            "illegal_command_form");
  // What our tools print is rcssserver's form.
  EXPECT_EQ(format_command(TrainerCommand{TrainerMoveBallCmd{1.0, 2.0, {}, 0.5, 0.25}}),
            "(move (ball) 1 2 0 0.5 0.25)");
}

}  // namespace
}  // namespace icp::protocol
