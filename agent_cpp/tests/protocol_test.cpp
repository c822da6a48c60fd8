// Parsing server messages (rcssserver v15+ format) and printing commands.
#include <gtest/gtest.h>

#include "icp/agent/commands.hpp"
#include "icp/agent/messages.hpp"
#include "icp/agent/server_params.hpp"
#include "icp/agent/sexp.hpp"

using namespace icp::agent;

TEST(Sexp, NestedListsAtomsAndStrings) {
  auto s = parse_sexp("(hear 12 our 3 \"a b\") ");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->head(), "hear");
  ASSERT_EQ(s->items.size(), 5u);
  EXPECT_EQ(s->items[1].number().value(), 12.0);
  EXPECT_EQ(s->items[4].atom, "\"a b\"");
  auto t = parse_sexp("((b) 1 -2.5e-1)");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->items[0].head(), "b");
  EXPECT_DOUBLE_EQ(t->items[2].number().value(), -0.25);
}

TEST(Sexp, MalformedInputIsAnErrorNotACrash) {
  std::string err;
  EXPECT_FALSE(parse_sexp("(a (b)", &err));
  EXPECT_EQ(err, "missing ')'");
  EXPECT_FALSE(parse_sexp("(a))", &err));
  EXPECT_FALSE(parse_sexp("", &err));
  EXPECT_FALSE(parse_sexp(std::string(200, '('), &err));
  EXPECT_FALSE(parse_sexp("(a \"open)", &err));
}

// The shape rcssserver's FullStateSenderPlayerV13 writes (v13..v19).
constexpr const char* kRcssFullState =
    "(fullstate 57 (pmode play_on) (vmode high normal) (count 1 20 3 0 1 0 2 0) "
    "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 1 2) "
    "((b) -3.5 12.25 0.5 -0.125) "
    "((p l 1 g) -50 0 0 0 0 0 (stamina 8000 1 1 130600)) "
    "((p l 7 0) -4.25 11.5 0.1 0.2 45 -30 (stamina 7000.5 0.9 1 130600) k) "
    "((p r 3 2) 10 -5 -0.4 0 179.5 0 2.5 30 (stamina 8000 1 1 130600) t))";

TEST(Messages, RcssserverFullState) {
  std::string err;
  auto m = msg::parse(kRcssFullState, &err);
  ASSERT_TRUE(m) << err;
  const auto& fs = std::get<msg::FullState>(*m);
  EXPECT_EQ(fs.time, 57);
  EXPECT_EQ(fs.playmode, "play_on");
  EXPECT_EQ(fs.score_own, 1);
  EXPECT_EQ(fs.score_opp, 2);
  EXPECT_EQ(fs.ball_pos, Vec2(-3.5, 12.25));
  EXPECT_EQ(fs.ball_vel, Vec2(0.5, -0.125));
  ASSERT_EQ(fs.players.size(), 3u);
  EXPECT_TRUE(fs.players[0].goalie);
  const auto& p7 = fs.players[1];
  EXPECT_EQ(p7.side, 'l');
  EXPECT_EQ(p7.unum, 7);
  EXPECT_FALSE(p7.goalie);
  EXPECT_EQ(p7.pos, Vec2(-4.25, 11.5));
  EXPECT_EQ(p7.vel, Vec2(0.1, 0.2));
  EXPECT_DOUBLE_EQ(p7.body, 45);
  EXPECT_DOUBLE_EQ(p7.neck, -30);
  EXPECT_DOUBLE_EQ(p7.stamina, 7000.5);
  EXPECT_DOUBLE_EQ(p7.effort, 0.9);
  EXPECT_TRUE(p7.kicked);
  const auto& r3 = fs.players[2];
  EXPECT_EQ(r3.side, 'r');
  EXPECT_DOUBLE_EQ(r3.body, 179.5);  // the pointing arm (2.5 30) is skipped
  EXPECT_TRUE(r3.tackling);
  EXPECT_FALSE(r3.kicked);
}

TEST(Messages, GoalieFlagFollowedByType) {
  auto m = msg::parse("(fullstate 1 (pmode before_kick_off) (score 0 0) ((b) 0 0 0 0) ((p r 1 g 0) 50 0 0 0 180 0))");
  ASSERT_TRUE(m);
  EXPECT_TRUE(std::get<msg::FullState>(*m).players.at(0).goalie);
}

TEST(Messages, InitThinkHearErrorAndOthers) {
  auto init = msg::parse("(init r 4 before_kick_off)");
  ASSERT_TRUE(init);
  EXPECT_EQ(std::get<msg::Init>(*init).side, 'r');
  EXPECT_EQ(std::get<msg::Init>(*init).unum, 4);
  EXPECT_EQ(std::get<msg::Init>(*init).playmode, "before_kick_off");
  EXPECT_TRUE(std::holds_alternative<msg::Think>(*msg::parse("(think)")));
  auto hear = msg::parse("(hear 10 referee goal_l_1)");
  ASSERT_TRUE(hear);
  EXPECT_EQ(std::get<msg::HearReferee>(*hear).message, "goal_l_1");
  EXPECT_EQ(std::get<msg::Error>(*msg::parse("(error illegal_command_form)")).what, "illegal_command_form");
  EXPECT_EQ(std::get<msg::Other>(*msg::parse("(sense_body 0 (view_mode high normal))")).head, "sense_body");
  std::string err;
  EXPECT_FALSE(msg::parse("(init x 4 play_on)", &err));
  EXPECT_FALSE(msg::parse("(fullstate 1 ((p l 2 0) 1 2))", &err));
  EXPECT_NE(err.find("x y vx vy body neck"), std::string::npos);
}

TEST(Messages, ServerParamUpdatesTheModelParameters) {
  auto m = msg::parse("(server_param (ball_decay 0.9) (kickable_margin 0.8) (goal_width 14.02) (unknown 3) (team_l_start \"\"))");
  ASSERT_TRUE(m);
  ServerParams p;
  EXPECT_EQ(p.apply(std::get<msg::ServerParam>(*m).body), 3);
  EXPECT_DOUBLE_EQ(p.ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(p.kickable_distance(), 0.3 + 0.085 + 0.8);
}

TEST(Commands, ProtocolText) {
  EXPECT_EQ(cmd::init("icp", 15, false), "(init icp (version 15))");
  EXPECT_EQ(cmd::init("icp", 15, true), "(init icp (version 15) (goalie))");
  EXPECT_EQ(cmd::kick(50, -30), "(kick 50.0000 -30.0000)");
  EXPECT_EQ(cmd::dash(100), "(dash 100.0000)");
  EXPECT_EQ(cmd::dash(100, 90), "(dash 100.0000 90.0000)");
  EXPECT_EQ(cmd::turn(12.5), "(turn 12.5000)");
  EXPECT_EQ(cmd::move(-10, 3), "(move -10.0000 3.0000)");
  EXPECT_EQ(cmd::done(), "(done)");
}
