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
      TrainerMoveBallCmd{1.5, -2.0, {}, {}},
      TrainerMoveBallCmd{1.5, -2.0, 0.5, 0.25},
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

}  // namespace
}  // namespace icp::protocol
