// The server's messages have rcssserver's form.
#include "icp/sim/messages.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/server_message_parser.hpp"
#include "icp/protocol/server_message_printer.hpp"
#include "icp/protocol/sexp.hpp"

namespace icp::sim {
namespace {

std::unique_ptr<Game> small_game() {
  const char* json = R"({
    "play_mode": "play_on",
    "ball": {"pos": [1.5, -2.25], "vel": [0.5, 0.0]},
    "teams": {
      "left": {"name": "ICP", "players": [{"unum": 2, "control": "external", "pos": [-30, -3]}]},
      "right": {"name": "Opp", "players": [
        {"unum": 1, "goalie": true, "control": "bot", "pos": [50, 0], "body": 180}]}
    }})";
  protocol::ServerParams sp;
  sp.noise = false;
  auto g = std::make_unique<Game>(sp, parse_scenario(json, "test"), 1);
  g->claim("ICP", false);
  return g;
}

std::vector<protocol::SExp> read_one(const std::string& text) {
  const auto r = protocol::read_sexps(text);
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.forms.size(), 1u) << text;
  return r.forms.empty() ? std::vector<protocol::SExp>{} : r.forms[0].items;
}

double num_of(const protocol::SExp& e) {
  double v = 0.0;
  EXPECT_TRUE(protocol::parse_number(e.text, v)) << e.text;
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
  const protocol::SExp& me = items[8];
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
  protocol::ServerParams sp;
  sp.noise = false;
  Game g(sp, parse_scenario(json, "t"), 1);
  ASSERT_TRUE(g.claim("R", false));
  for (int k = 0; k < 3; ++k) g.step();
  ASSERT_EQ(g.referee().score()[1], 1);
  EXPECT_NE(format_fullstate(g, 0).find("(pmode goal_r) "), std::string::npos);
  EXPECT_NE(format_fullstate(g, 0).find("(score 1 0)"), std::string::npos);
  EXPECT_EQ(format_score(g, 'r'), "(score 3 1 0)");
}

TEST(ServerMessages, SenseBodyAndHearPlayer) {
  auto gp = small_game();
  Game& g = *gp;
  g.submit(0, protocol::DashCmd{100.0, 0.0});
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
  EXPECT_EQ(format_hear_player(5, -30.4, true, 3, "go"), "(hear 5 -30 our 3 \"go\")");
  EXPECT_EQ(format_hear_player(5, 10.0, false, 3, "go"), "(hear 5 10 opp \"go\")");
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

TEST(ServerMessages, TrainerLookIsATypedProtocolMessage) {
  auto gp = small_game();
  const std::string text = format_look(*gp);
  const auto m = protocol::parse_server_message(text);
  ASSERT_TRUE(m) << text;
  const auto* look = std::get_if<protocol::LookReply>(&*m);
  ASSERT_NE(look, nullptr) << text;
  EXPECT_EQ(look->ball_pos, gp->world().ball().pos);
  ASSERT_GE(look->players.size(), 2u);
  EXPECT_EQ(look->players[0].team, "ICP");
  EXPECT_EQ(protocol::format_server_message(*m), text);
}

std::string rcssserver19(const std::string& name) {
  std::ifstream in(std::string(ICP_PROTOCOL_GOLDEN_DIR "/rcssserver19/") + name);
  EXPECT_TRUE(in) << name;
  std::string line;
  std::getline(in, line);
  return line;
}

// A fresh player's sense_body is rcssserver 19's, byte for byte, in the
// version the client asked for: v18+ with change_focus and focus_point.
TEST(ServerMessages, SenseBodySpeaksTheClientsVersion) {
  PlayerState fresh;
  EXPECT_EQ(format_sense_body(0, fresh, 15), rcssserver19("sense_body_v15.txt"));
  EXPECT_EQ(format_sense_body(0, fresh, 19), rcssserver19("sense_body_v19.txt"));
  fresh.focus_dist = 10;
  fresh.focus_dir = 20;
  fresh.counts.change_focus = 1;
  const std::string moved = format_sense_body(0, fresh, 18);
  EXPECT_NE(moved.find("(change_view 0) (change_focus 1) (arm "), std::string::npos) << moved;
  EXPECT_EQ(moved.substr(moved.size() - 21), " (focus_point 10 20))") << moved;
}

TEST(ServerMessages, FullstateV18HasTheFocusCountAndPoints) {
  auto gp = small_game();
  const std::string v15 = format_fullstate(*gp, 0, 15);
  const std::string v19 = format_fullstate(*gp, 0, 19);
  EXPECT_NE(v15.find("(count 0 0 0 0 0 0 0 0)"), std::string::npos) << v15;
  EXPECT_EQ(v15.find("focus_point"), std::string::npos) << v15;
  EXPECT_NE(v19.find("(count 0 0 0 0 0 0 0 0 0)"), std::string::npos) << v19;
  EXPECT_NE(v19.find(" 0 (focus_point 0 0) (stamina "), std::string::npos) << v19;
}

// rcssserver's see_global (serializercoachstdv7.cpp): the objects of a look
// after `(see_global T`.
TEST(ServerMessages, SeeGlobalIsTheLookUnderItsOwnHead) {
  auto gp = small_game();
  const std::string look = format_look(*gp);
  const std::string see = format_see_global(*gp);
  ASSERT_EQ(see.rfind("(see_global 0 ((g l) -52.5 0) ((g r) 52.5 0) ((b) 1.5 -2.25 0.5 0)", 0), 0u)
      << see;
  EXPECT_EQ(see.substr(std::string("(see_global").size()),
            look.substr(std::string("(ok look").size()));
  const auto m = protocol::parse_server_message(see);
  ASSERT_TRUE(m) << see;
  EXPECT_EQ(protocol::format_server_message(*m), see);
}

}  // namespace
}  // namespace icp::sim
