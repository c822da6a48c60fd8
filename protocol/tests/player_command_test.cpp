// Player commands: every one round-trips through printer and parser; bad input
// gives rcssserver's error words and says what is wrong.
#include <gtest/gtest.h>

#include <set>
#include <variant>

#include "icp/protocol/command_parser.hpp"
#include "icp/protocol/command_printer.hpp"

namespace icp::protocol {
namespace {

TEST(PlayerCommands, EveryCommandRoundTrips) {
  const std::vector<PlayerCommand> all = {InitCmd{"ICPGolog", 15.0, false},
                                          InitCmd{"Opp-2", 19.0, true},
                                          ReconnectCmd{"ICPGolog", 3},
                                          ByeCmd{},
                                          DashCmd{100.0, 0.0},
                                          DashCmd{-50.5, -45.0},
                                          TurnCmd{-30.25},
                                          KickCmd{80.0, 12.5},
                                          MoveCmd{-10.0, 5.5},
                                          CatchCmd{-20.0},
                                          TurnNeckCmd{45.0},
                                          TackleCmd{30.0, false},
                                          TackleCmd{-45.0, true},
                                          SayCmd{"pass2"},
                                          DoneCmd{},
                                          ChangeViewCmd{"wide", "high"},
                                          ChangeViewCmd{"narrow", ""},
                                          ChangeFocusCmd{10.0, -20.5},
                                          SenseBodyCmd{},
                                          ScoreCmd{},
                                          IgnoredCmd{"synch_see", {}},
                                          IgnoredCmd{"clang", {"(ver 7 8)"}}};
  // Every alternative is in the list: a new command fails here until it is.
  std::set<std::size_t> alternatives;
  for (const PlayerCommand& c : all) alternatives.insert(c.index());
  EXPECT_EQ(alternatives.size(), std::variant_size_v<PlayerCommand>);
  for (const PlayerCommand& c : all) {
    const std::string text = format_command(c);
    const auto parsed = parse_player_message(text);
    ASSERT_TRUE(parsed.ok()) << text << ": " << parsed.detail;
    ASSERT_EQ(parsed.commands.size(), 1u) << text;
    EXPECT_EQ(parsed.commands[0], c) << text;
  }
}

TEST(PlayerCommands, RcssserverClientForms) {
  auto one = [](const std::string& s) {
    const auto p = parse_player_message(s);
    EXPECT_TRUE(p.ok()) << s << ": " << p.detail;
    EXPECT_EQ(p.commands.size(), 1u) << s;
    return p.commands.empty() ? PlayerCommand{DoneCmd{}} : p.commands[0];
  };
  EXPECT_EQ(one("(dash 100)"), PlayerCommand(DashCmd{100.0, 0.0}));
  EXPECT_EQ(one(std::string("(turn 30)\0", 10)), PlayerCommand(TurnCmd{30.0}));
  EXPECT_EQ(one("(kick 1e2 -1.5e1)"), PlayerCommand(KickCmd{100.0, -15.0}));
  EXPECT_EQ(one("(init ICP (version 15) (goalie))"), PlayerCommand(InitCmd{"ICP", 15.0, true}));
  EXPECT_EQ(one("(init ICP)"), PlayerCommand(InitCmd{"ICP", 3.0, false}));
  EXPECT_EQ(one("(say hello)"), PlayerCommand(SayCmd{"hello"}));
  EXPECT_EQ(one("(move +3 -4)"), PlayerCommand(MoveCmd{3.0, -4.0}));
  const auto many = parse_player_message("(turn 10)(turn_neck -20) (done)\n");
  ASSERT_TRUE(many.ok());
  EXPECT_EQ(many.commands,
            (std::vector<PlayerCommand>{TurnCmd{10.0}, TurnNeckCmd{-20.0}, DoneCmd{}}));
}

TEST(PlayerCommands, BadInputGivesRcssserverErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"(dash)", "illegal_command_form"},
      {"(dash abc)", "illegal_command_form"},
      {"(dash nan)", "illegal_command_form"},
      {"(dash inf)", "illegal_command_form"},
      {"(dash 1 2 3)", "illegal_command_form"},
      {"(kick 10)", "illegal_command_form"},
      {"(dash 10", "illegal_command_form"},
      {"dash 10)", "illegal_command_form"},
      {"((dash 10))", "illegal_command_form"},
      {"", "illegal_command_form"},
      {"(init)", "illegal_command_form"},
      {"(init (version 15))", "illegal_command_form"},
      {"(init ICP (version x))", "illegal_command_form"},
      {"(reconnect ICP 12)", "illegal_command_form"},
      {"(change_view huge)", "illegal_command_form"},
      {"(tackle)", "illegal_command_form"},
      {"(tackle 10 maybe)", "illegal_command_form"},
      {"(fly 10)", "illegal_command_form"},
      {"(clang 7 8)", "illegal_command_form"},
  };
  for (const auto& [text, word] : cases) {
    const auto p = parse_player_message(text);
    EXPECT_EQ(p.error, word) << "'" << text << "'";
    EXPECT_FALSE(p.detail.empty());
  }
  // The good commands of a datagram survive a bad one.
  const auto mixed = parse_player_message("(turn 5)(fly)(done)");
  EXPECT_EQ(mixed.error, "illegal_command_form");
  EXPECT_EQ(mixed.commands, (std::vector<PlayerCommand>{TurnCmd{5.0}, DoneCmd{}}));
  // Deep nesting is refused, not recursed into.
  EXPECT_EQ(parse_player_message(std::string(100, '(') + std::string(100, ')')).error,
            "illegal_command_form");
}

TEST(PlayerCommands, NumbersPrintExactly) {
  const PlayerCommand kick = KickCmd{87.123456789, -0.000123456789};
  EXPECT_EQ(format_command(kick), "(kick 87.123456789 -0.000123456789)");
  EXPECT_EQ(parse_player_message(format_command(kick)).commands.at(0), kick);
  EXPECT_EQ(format_command(PlayerCommand{DashCmd{80.0, 0.0}}), "(dash 80 0)");
  EXPECT_EQ(format_command(PlayerCommand{InitCmd{"icp", 15.0, true}}),
            "(init icp (version 15) (goalie))");
  EXPECT_EQ(format_command(PlayerCommand{ReconnectCmd{"icp", 3}}), "(reconnect icp 3)");
}

TEST(PlayerCommands, MalformedInputSaysWhatIsWrong) {
  const auto p = parse_player_message("(kick 10)");
  EXPECT_EQ(p.error, "illegal_command_form");
  EXPECT_NE(p.detail.find("expects (kick POWER DIR)"), std::string::npos) << p.detail;
  const auto q = parse_player_message("(dash 10");
  EXPECT_NE(q.detail.find("missing ')'"), std::string::npos) << q.detail;
  const auto r = parse_player_message("(fly 10)");
  EXPECT_EQ(r.detail, "unknown command 'fly'");
}

}  // namespace
}  // namespace icp::protocol
