// Protocol: every client command round-trips through printer and parser; bad
// input gives rcssserver's error words; server messages have rcssserver's form.
#include <gtest/gtest.h>

#include <memory>

#include "icp/sim/command_parser.hpp"
#include "icp/sim/messages.hpp"
#include "icp/sim/param_table.hpp"
#include "icp/sim/sexp.hpp"

namespace icp::sim {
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
                                          IgnoredCmd{"sense_body"},
                                          IgnoredCmd{"synch_see"}};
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
      {"(fly 10)", "unknown_command"},
  };
  for (const auto& [text, word] : cases) {
    const auto p = parse_player_message(text);
    EXPECT_EQ(p.error, word) << "'" << text << "'";
    EXPECT_FALSE(p.detail.empty());
  }
  // The good commands of a datagram survive a bad one.
  const auto mixed = parse_player_message("(turn 5)(fly)(done)");
  EXPECT_EQ(mixed.error, "unknown_command");
  EXPECT_EQ(mixed.commands, (std::vector<PlayerCommand>{TurnCmd{5.0}, DoneCmd{}}));
  // Deep nesting is refused, not recursed into.
  EXPECT_EQ(parse_player_message(std::string(100, '(') + std::string(100, ')')).error,
            "illegal_command_form");
}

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

std::unique_ptr<Game> small_game() {
  const char* json = R"({
    "play_mode": "play_on",
    "ball": {"pos": [1.5, -2.25], "vel": [0.5, 0.0]},
    "teams": {
      "left": {"name": "ICP", "players": [{"unum": 2, "control": "external", "pos": [-30, -3]}]},
      "right": {"name": "Opp", "players": [
        {"unum": 1, "goalie": true, "control": "bot", "pos": [50, 0], "body": 180}]}
    }})";
  ServerParams sp;
  sp.noise = false;
  auto g = std::make_unique<Game>(sp, parse_scenario(json, "test"), 1);
  g->claim("ICP", false);
  return g;
}

std::vector<SExp> read_one(const std::string& text) {
  const auto r = read_sexps(text);
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.forms.size(), 1u) << text;
  return r.forms.empty() ? std::vector<SExp>{} : r.forms[0].items;
}

double num_of(const SExp& e) {
  double v = 0.0;
  EXPECT_TRUE(parse_number(e.text, v)) << e.text;
  return v;
}

TEST(ServerMessages, FullstateHasRcssserverV15Form) {
  auto gp = small_game();
  Game& g = *gp;
  const std::string fs = format_fullstate(g, 0);
  EXPECT_EQ(
      fs.rfind(
          "(fullstate 0 (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0) "
          "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 1.5 -2.25 0.5 0) ",
          0),
      0u)
      << fs;
  const auto items = read_one(fs);
  ASSERT_GE(items.size(), 10u);
  EXPECT_EQ(items[0].text, "fullstate");
  // Players: ((p l 2 0) x y vx vy body neck (stamina s e r c)) and the goalie with g.
  const SExp& me = items[8];
  ASSERT_TRUE(me.is_list());
  EXPECT_EQ(to_string(me.items[0]), "(p l 2 0)");
  EXPECT_DOUBLE_EQ(num_of(me.items[1]), -30.0);
  EXPECT_DOUBLE_EQ(num_of(me.items[2]), -3.0);
  EXPECT_EQ(to_string(me.items[7]), "(stamina 8000 1 1 130600)");
  EXPECT_EQ(to_string(items[9].items[0]), "(p r 1 g 0)");
  EXPECT_DOUBLE_EQ(num_of(items[9].items[5]), 180.0);
}

TEST(ServerMessages, FullstateScoreIsFromTheReceiversSide) {
  const char* json = R"({"play_mode": "play_on", "ball": {"pos": [-50, 0], "vel": [-3, 0]},
    "teams": {"right": {"name": "R", "players": [{"unum": 7, "control": "external", "pos": [0, 0]}]}}})";
  ServerParams sp;
  sp.noise = false;
  Game g(sp, parse_scenario(json, "t"), 1);
  ASSERT_TRUE(g.claim("R", false));
  for (int k = 0; k < 3; ++k) g.step();
  ASSERT_EQ(g.referee().score()[1], 1);
  EXPECT_NE(format_fullstate(g, 0).find("(pmode goal_r) "), std::string::npos);
  EXPECT_NE(format_fullstate(g, 0).find("(score 1 0)"), std::string::npos);
  EXPECT_EQ(format_score(g, 'r'), "(score 3 1 0)");
}

TEST(ServerMessages, SenseBodyInitHearAndErrors) {
  auto gp = small_game();
  Game& g = *gp;
  g.submit(0, DashCmd{100.0, 0.0});
  g.step();
  const auto sb = read_one(format_sense_body(g.time(), g.world().player(0)));
  ASSERT_GE(sb.size(), 14u);
  EXPECT_EQ(sb[0].text, "sense_body");
  EXPECT_EQ(sb[1].text, "1");
  EXPECT_EQ(to_string(sb[2]), "(view_mode high normal)");
  EXPECT_EQ(to_string(sb[3]), "(stamina 7945 1 130555)");
  EXPECT_EQ(to_string(sb[4]), "(speed 0.24 0)");
  EXPECT_EQ(to_string(sb[5]), "(head_angle 0)");
  EXPECT_EQ(to_string(sb[7]), "(dash 1)");
  EXPECT_EQ(format_init_reply('l', 2, PlayMode::BeforeKickOff), "(init l 2 before_kick_off)");
  EXPECT_EQ(format_reconnect_reply('r', PlayMode::PlayOn), "(reconnect r play_on)");
  EXPECT_EQ(format_hear_referee(12, "kick_in_r"), "(hear 12 referee kick_in_r)");
  EXPECT_EQ(format_hear_player(5, -30.4, true, 3, "go"), "(hear 5 -30 our 3 \"go\")");
  EXPECT_EQ(format_hear_player(5, 10.0, false, 3, "go"), "(hear 5 10 opp \"go\")");
  EXPECT_EQ(format_error("unknown_command"), "(error unknown_command)");
}

TEST(ServerMessages, ParamsAreWellFormedAndCarryTheValuesInForce) {
  ServerParams sp;
  sp.ball_decay = 0.9;
  for (const std::string& text : {format_server_param(sp, true),
                                  format_player_param(PlayerParams{}), format_player_type(sp)}) {
    const auto items = read_one(text);
    ASSERT_FALSE(items.empty());
    for (std::size_t i = 1; i < items.size(); ++i) {
      ASSERT_TRUE(items[i].is_list()) << text;
      ASSERT_EQ(items[i].items.size(), 2u) << to_string(items[i]);
      double v = 0.0;
      EXPECT_TRUE(parse_number(items[i].items[1].text, v)) << to_string(items[i]);
    }
  }
  const std::string spm = format_server_param(sp, true);
  EXPECT_NE(spm.find("(ball_decay 0.9)"), std::string::npos);
  EXPECT_NE(spm.find("(kickable_margin 0.7)"), std::string::npos);
  EXPECT_NE(spm.find("(synch_mode 1)"), std::string::npos);
  EXPECT_NE(spm.find("(half_time 300)"), std::string::npos);
  ServerParams changed;
  ASSERT_TRUE(set_server_param(changed, "half_time_cycles", 100));
  EXPECT_EQ(changed.half_time_cycles, 100);
  EXPECT_FALSE(set_server_param(changed, "no_such_param", 1));
}

TEST(ServerMessages, TrainerLook) {
  auto gp = small_game();
  Game& g = *gp;
  const auto items = read_one(format_look(g));
  ASSERT_GE(items.size(), 8u);
  EXPECT_EQ(items[0].text, "ok");
  EXPECT_EQ(items[1].text, "look");
  EXPECT_EQ(to_string(items[3]), "((g l) -52.5 0)");
  EXPECT_EQ(to_string(items[5]), "((b) 1.5 -2.25 0.5 0)");
  EXPECT_EQ(to_string(items[6].items[0]), "(p \"ICP\" 2)");
  EXPECT_EQ(to_string(items[7].items[0]), "(p \"Opp\" 1 goalie)");
}

}  // namespace
}  // namespace icp::sim
