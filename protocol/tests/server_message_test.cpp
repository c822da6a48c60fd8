// Server messages: rcssserver's golden forms parse to the values a player
// needs, this server's forms print back to the same text, malformed known
// messages are clear errors.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>

#include "icp/protocol/server_message_parser.hpp"
#include "icp/protocol/server_message_printer.hpp"

namespace icp::protocol {
namespace {

// The shape rcssserver's FullStateSenderPlayerV13 writes (v13..v19).
constexpr const char* kRcssFullState =
    "(fullstate 57 (pmode play_on) (vmode high normal) (count 1 20 3 0 1 0 2 0) "
    "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 1 2) "
    "((b) -3.5 12.25 0.5 -0.125) "
    "((p l 1 g) -50 0 0 0 0 0 (stamina 8000 1 1 130600)) "
    "((p l 7 0) -4.25 11.5 0.1 0.2 45 -30 (stamina 7000.5 0.9 1 130600) k) "
    "((p r 3 2) 10 -5 -0.4 0 179.5 0 2.5 30 (stamina 8000 1 1 130600) t))";

// What this server sends (sim's format_fullstate), golden.
constexpr const char* kServerFullState =
    "(fullstate 12 (pmode kick_off_l) (vmode low wide) (count 1 2 3 0 1 4 1 0) "
    "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 1) "
    "((b) 1.5 -2.25 0.5 0) "
    "((p l 2 0) -30 -3 0.123457 0 90 -20 (stamina 7945 1 1 130555) k) "
    "((p r 1 g 0) 50 0 0 0 180 0 (stamina 8000 1 1 130600) t))";

ServerMessage parse_ok(const std::string& text) {
  std::string error;
  const auto m = parse_server_message(text, &error);
  EXPECT_TRUE(m) << text << ": " << error;
  return m.value_or(OtherMessage{"none"});
}

TEST(ServerMessages, RcssserverFullState) {
  const ServerMessage m = parse_ok(kRcssFullState);
  const auto& fs = std::get<FullState>(m);
  EXPECT_EQ(fs.time, 57);
  EXPECT_EQ(fs.play_mode, "play_on");
  EXPECT_EQ(fs.counts[1], 20);
  EXPECT_EQ(fs.score_own, 1);
  EXPECT_EQ(fs.score_opp, 2);
  EXPECT_EQ(fs.ball_pos, Eigen::Vector2d(-3.5, 12.25));
  EXPECT_EQ(fs.ball_vel, Eigen::Vector2d(0.5, -0.125));
  ASSERT_EQ(fs.players.size(), 3u);
  EXPECT_TRUE(fs.players[0].goalie);
  const auto& p7 = fs.players[1];
  EXPECT_EQ(p7.side, 'l');
  EXPECT_EQ(p7.unum, 7);
  EXPECT_FALSE(p7.goalie);
  EXPECT_EQ(p7.pos, Eigen::Vector2d(-4.25, 11.5));
  EXPECT_EQ(p7.vel, Eigen::Vector2d(0.1, 0.2));
  EXPECT_DOUBLE_EQ(p7.body, 45);
  EXPECT_DOUBLE_EQ(p7.neck, -30);
  EXPECT_DOUBLE_EQ(p7.stamina, 7000.5);
  EXPECT_DOUBLE_EQ(p7.effort, 0.9);
  EXPECT_TRUE(p7.kicked);
  const auto& r3 = fs.players[2];
  EXPECT_EQ(r3.side, 'r');
  EXPECT_EQ(r3.type, 2);
  EXPECT_DOUBLE_EQ(r3.body, 179.5);  // the pointing arm (2.5 30) is skipped
  EXPECT_TRUE(r3.tackling);
  EXPECT_FALSE(r3.kicked);
}

TEST(ServerMessages, GoalieFlagFollowedByType) {
  const auto m = parse_ok(
      "(fullstate 1 (pmode before_kick_off) (score 0 0) ((b) 0 0 0 0) ((p r 1 g 0) 50 0 0 0 180 "
      "0))");
  EXPECT_TRUE(std::get<FullState>(m).players.at(0).goalie);
}

// golden/server_messages.txt: one message a line, in this server's form
// (also for other readers of the protocol, such as the viewer's).
TEST(ServerMessages, TheGoldenMessagesPrintBackToTheSameText) {
  std::ifstream in(ICP_PROTOCOL_GOLDEN_DIR "/server_messages.txt");
  ASSERT_TRUE(in) << ICP_PROTOCOL_GOLDEN_DIR;
  int count = 0;
  for (std::string text; std::getline(in, text);) {
    if (text.empty()) continue;
    ++count;
    const ServerMessage m = parse_ok(text);
    EXPECT_FALSE(std::holds_alternative<OtherMessage>(m)) << text;
    EXPECT_EQ(format_server_message(m), text);
    EXPECT_EQ(parse_ok(format_server_message(m)), m) << text;
  }
  EXPECT_GE(count, 10);
  EXPECT_EQ(format_server_message(parse_ok(kServerFullState)), kServerFullState);
}

TEST(ServerMessages, EveryKindIsRecognised) {
  const auto init = std::get<InitReply>(parse_ok("(init r 4 before_kick_off)"));
  EXPECT_EQ(init, (InitReply{'r', 4, "before_kick_off"}));
  EXPECT_TRUE(std::holds_alternative<TrainerInitReply>(parse_ok("(init ok)")));
  EXPECT_EQ(format_server_message(TrainerInitReply{}), "(init ok)");
  EXPECT_EQ(std::get<ReconnectReply>(parse_ok("(reconnect l play_on)")),
            (ReconnectReply{'l', "play_on"}));
  EXPECT_TRUE(std::holds_alternative<Think>(parse_ok("(think)")));
  EXPECT_EQ(std::get<HearReferee>(parse_ok("(hear 10 referee goal_l_1)")),
            (HearReferee{10, "goal_l_1", false}));
  EXPECT_EQ(std::get<ErrorMessage>(parse_ok("(error illegal_command_form)")).word,
            "illegal_command_form");
  EXPECT_TRUE(std::holds_alternative<ServerParamMessage>(parse_ok("(server_param (a 1))")));
  const auto sb = std::get<SenseBody>(
      parse_ok("(sense_body 4 (view_mode low wide) (stamina 7945 0.9 130555) (speed 0.24 -3) "
               "(head_angle 20) (dash 2) (tackle (expires 3) (count 1)))"));
  EXPECT_EQ(sb.time, 4);
  EXPECT_EQ(sb.view_width, "wide");
  EXPECT_DOUBLE_EQ(sb.effort, 0.9);
  EXPECT_DOUBLE_EQ(sb.speed, 0.24);
  EXPECT_EQ(sb.speed_dir, -3);
  EXPECT_EQ(sb.head_angle, 20);
  EXPECT_EQ(sb.dash, 2);
  EXPECT_EQ(sb.tackle_expires, 3);
  EXPECT_EQ(sb.tackle_count, 1);
  EXPECT_EQ(std::get<HearPlayer>(parse_ok("(hear 3 -30 our 2 \"go\")")),
            (HearPlayer{3, -30, true, 2, "go"}));
  EXPECT_EQ(std::get<HearPlayer>(parse_ok("(hear 3 10 opp \"go\")")),
            (HearPlayer{3, 10, false, 0, "go"}));
  EXPECT_EQ(std::get<ScoreMessage>(parse_ok("(score 30 1 0)")), (ScoreMessage{30, 1, 0}));
  EXPECT_EQ(std::get<OtherMessage>(parse_ok("(player_type (id 0))")).head, "player_type");
  EXPECT_EQ(std::get<OkReply>(parse_ok("(ok change_mode)")),
            (OkReply{OkReply::Command::ChangeMode}));
  EXPECT_EQ(std::get<OkSwitchReply>(parse_ok("(ok eye on)")),
            (OkSwitchReply{OkSwitchReply::Sense::Eye, true}));
  EXPECT_EQ(std::get<OtherMessage>(parse_ok("(ok check_ball 3 in_field)")).head, "ok");
  EXPECT_EQ(std::variant_size_v<ServerMessage>, 16u);
}

TEST(ServerMessages, SeeObjectsByNameTeamAndNumber) {
  const auto see = std::get<SeeMessage>(parse_ok(
      "(see 7 ((f t l 10) 40.4 -76) ((b) 2 0 0.48 -0.1) "
      "((p \"R\" 1 goalie) 12.2 -20 -0.24 0.1 90 45 30 k) ((p \"L\") 44.7 -3) ((P) 2 180))"));
  EXPECT_EQ(see.time, 7);
  ASSERT_EQ(see.objects.size(), 5u);
  EXPECT_EQ(see.objects[0].name, "f t l 10");
  EXPECT_FALSE(see.objects[0].team);
  EXPECT_DOUBLE_EQ(see.objects[0].dist, 40.4);
  EXPECT_EQ(see.objects[0].dir, -76);
  EXPECT_DOUBLE_EQ(see.objects[1].dist_chg.value_or(0), 0.48);
  EXPECT_DOUBLE_EQ(see.objects[1].dir_chg.value_or(0), -0.1);
  EXPECT_FALSE(see.objects[1].body_dir);
  // rcssserver's pointing direction and kick flag after the head are not kept.
  const SeenObject& goalie = see.objects[2];
  EXPECT_EQ(goalie.name, "p");
  EXPECT_EQ(goalie.team, "R");
  EXPECT_EQ(goalie.unum, 1);
  EXPECT_TRUE(goalie.goalie);
  EXPECT_EQ(goalie.body_dir, 90);
  EXPECT_EQ(goalie.head_dir, 45);
  EXPECT_EQ(see.objects[3].team, "L");
  EXPECT_FALSE(see.objects[3].unum);
  EXPECT_EQ(see.objects[4].name, "P");
}

TEST(ServerMessages, LookReplyIsTheTrainersGlobalView) {
  const auto look = std::get<LookReply>(
      parse_ok("(ok look 30 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 1 2 0.5 -0.5) "
               "((p \"L\" 2) -30 -3 0.1 0 90 -20) ((p \"R\" 1 goalie) 50 0 0 0 180 0))"));
  EXPECT_EQ(look.time, 30);
  EXPECT_EQ(look.goal_r, Eigen::Vector2d(52.5, 0));
  EXPECT_EQ(look.ball_pos, Eigen::Vector2d(1, 2));
  EXPECT_EQ(look.ball_vel, Eigen::Vector2d(0.5, -0.5));
  ASSERT_EQ(look.players.size(), 2u);
  EXPECT_EQ(look.players[0], (LookPlayer{"L", 2, false, {-30, -3}, {0.1, 0}, 90, -20}));
  EXPECT_TRUE(look.players[1].goalie);
  EXPECT_EQ(look.players[1].team, "R");
}

TEST(ServerMessages, MalformedInputIsAClearError) {
  const std::pair<const char*, const char*> cases[] = {
      {"(init x 4 play_on)", "init reply is not (init l|r UNUM PLAYMODE)"},
      {"(reconnect 3)", "reconnect reply is not (reconnect l|r PLAYMODE)"},
      {"(fullstate 1 ((p l 2 0) 1 2))", "fullstate player needs x y vx vy body neck"},
      {"(fullstate 1 ((b) 1 2))", "fullstate ball needs x y vx vy"},
      {"(fullstate x)", "fullstate without a time"},
      {"(fullstate 1 ((p x 2 0) 1 2 3 4 5 6))", "fullstate player id is not (p l|r N ...)"},
      {"(think", "missing ')' at offset 6"},
      {"think", "message is not a (head ...) list"},
      {"(hear 3 -30 our 2)", "hear from a player without a message"},
      {"(see x)", "see without a time"},
      {"(see 1 (f c) 10 0)", "see object is not ((NAME ...) DIST DIR ...)"},
      {"(see 1 ((\"R\") 10 0))", "see object is not ((NAME ...) DIST DIR ...)"},
      {"(see 1 ((b) 10))", "see object needs a distance and a direction"},
      {"(ok look x)", "look without a time"},
      {"(ok look 1 ((b) 1 2))", "look ball needs x y vx vy"},
      {"(ok look 1 ((g l) 1))", "look goal needs x y"},
      {"(ok look 1 ((p L 2) 1 2 3 4 5 6))", "look player id is not (p \"TEAM\" UNUM [goalie])"},
      {"(ok look 1 ((p \"L\" 2) 1 2 3 4 5))", "look player needs x y vx vy body neck"},
      {"(ok look 1 ((f c) 0 0))", "look object is not a goal, the ball or a player"},
      {"(ok look 1 (b) 0 0)", "look object is not ((NAME ...) X Y ...)"},
      // The fuzzer's: a list for the message read as an empty one.
      {"(hear 3000 referee ((p l 7 0) 1 2))",
       "hear from the referee is not (hear TIME referee MESSAGE)"},
      {"(hear 3 -30 our 2 (go))", "hear from a player without a message"},
  };
  for (const auto& [text, message] : cases) {
    std::string error;
    EXPECT_FALSE(parse_server_message(text, &error)) << text;
    EXPECT_EQ(error, message) << text;
  }
}

TEST(ServerMessages, AnIntegerFieldBeyondIntIsClampedNotCastUndefined) {
  // Found by tests/protocol/test_fuzz_server_message.sh: a see time of 5.6e81
  // was a double-to-int cast out of range (UBSan) in the body's reader.
  constexpr int kMax = std::numeric_limits<int>::max();
  const std::string long_time(82, '5');
  EXPECT_EQ(std::get<SeeMessage>(parse_ok("(see " + long_time + "0)")).time, kMax);
  const auto see = std::get<SeeMessage>(
      parse_ok("(see 1 ((b) 1 -1e40 0 0) ((p \"R\" 1e12) 1 2 3 4 5e20 -5e20))"));
  EXPECT_EQ(see.objects.at(0).dir, std::numeric_limits<int>::min());
  EXPECT_EQ(see.objects.at(1).unum, kMax);
  EXPECT_EQ(see.objects.at(1).body_dir, kMax);
  EXPECT_EQ(see.objects.at(1).head_dir, std::numeric_limits<int>::min());
  EXPECT_EQ(std::get<HearReferee>(parse_ok("(hear 1e99 referee play_on)")).time, kMax);
  EXPECT_EQ(std::get<InitReply>(parse_ok("(init l -1e99 play_on)")).unum,
            std::numeric_limits<int>::min());
}

TEST(ServerMessages, AListWhereAWordBelongsIsIgnoredNotReadAsAnEmptyWord) {
  // Found by the fuzzer: these read as "" and printed as "(view_mode low )",
  // which reads back as the defaults, so print and parse disagreed.
  const auto sb = std::get<SenseBody>(parse_ok("(sense_body 250 (view_mode low (l r) 62.8 0))"));
  EXPECT_EQ(sb.view_quality, SenseBody{}.view_quality);
  EXPECT_EQ(sb.view_width, SenseBody{}.view_width);
  const auto fs = std::get<FullState>(parse_ok("(fullstate 3 (pmode (x)) (vmode (a) wide))"));
  EXPECT_EQ(fs.play_mode, FullState{}.play_mode);
  EXPECT_EQ(fs.view_width, FullState{}.view_width);
  EXPECT_EQ(format_server_message(parse_ok(format_server_message(sb))), format_server_message(sb));
}

}  // namespace
}  // namespace icp::protocol
