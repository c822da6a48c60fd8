// The visual sensor: rcssserver's quantisation, view cone and short names.
#include <gtest/gtest.h>

#include <memory>

#include "icp/protocol/server_message_parser.hpp"
#include "icp/protocol/server_message_printer.hpp"
#include "icp/protocol/sexp.hpp"
#include "icp/sim/see_message.hpp"

namespace icp::sim {
namespace {

TEST(See, DistanceQuantisationIsRcssservers) {
  // exp(rint(log(10) / 0.1) * 0.1) = exp(2.3) = 9.974 -> 10.0
  EXPECT_DOUBLE_EQ(quantize_distance(10.0, 0.1), 10.0);
  // exp(rint(log(62.5) / 0.01) * 0.01) = exp(4.14) = 62.80 -> 62.8
  EXPECT_NEAR(quantize_distance(62.5, 0.01), 62.8, 1e-9);
  // Coarser far away: 45 m with qstep 0.1 is exp(3.8) = 44.70 -> 44.7
  EXPECT_NEAR(quantize_distance(45.0, 0.1), 44.7, 1e-9);
  EXPECT_EQ(landmarks().size(), 55u);  // 53 flags and 2 goals
}

std::unique_ptr<Game> game_with(const std::string& players_json, Eigen::Vector2d ball) {
  const std::string json = R"({"play_mode": "play_on", "ball": {"pos": [)" +
                           std::to_string(ball.x()) + ", " + std::to_string(ball.y()) +
                           R"(], "vel": [0.5, 0]}, "teams": {"left": {"name": "L", "players": [
      {"unum": 2, "control": "bot", "bot": {"type": "stand"}, "pos": [-10, 0], "body": 0}]},
      "right": {"name": "R", "players": [)" +
                           players_json + "]}}}";
  protocol::ServerParams sp;
  sp.noise = false;
  return std::make_unique<Game>(sp, parse_scenario(json, "see"), 1);
}

std::vector<std::string> entries(const std::string& see) {
  const auto r = protocol::read_sexps(see);
  EXPECT_TRUE(r.ok()) << r.error;
  std::vector<std::string> out;
  for (std::size_t i = 2; i < r.forms.at(0).items.size(); ++i) {
    out.push_back(to_string(r.forms[0].items[i]));
  }
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& prefix) {
  for (const auto& e : v) {
    if (e.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

TEST(See, ConeNamesAndChanges) {
  auto g = game_with(R"({"unum": 5, "control": "bot", "pos": [-5, 1], "body": 180},
                        {"unum": 6, "control": "bot", "pos": [-12, 0], "body": 90},
                        {"unum": 7, "control": "bot", "pos": [-30, 0], "body": 90})",
                     {-8.0, 0.0});
  Rng rng(1);
  const std::string see = format_see(*g, 0, VisualParams{}, rng);
  EXPECT_EQ(see.rfind("(see 0 ", 0), 0u) << see;
  const auto e = entries(see);
  // Facing +x from (-10, 0): the centre flag 10 m straight ahead, the right goal far ahead.
  EXPECT_TRUE(has(e, "((f c) 10 0)")) << see;
  EXPECT_TRUE(has(e, "((g r) 62.8 0)")) << see;
  EXPECT_FALSE(has(e, "((g l)")) << see;  // behind
  // The ball 2 m ahead moving at 0.5 m/cycle away: distance change
  // 2 * rint(0.25 / 0.02) * 0.02 = 2 * 0.24 (rint rounds half to even).
  EXPECT_TRUE(has(e, "((b) 2 0 0.48 0)")) << see;
  // Right 5 ahead-left, 5.099 m: exp(rint(log(5.099) / 0.1) * 0.1) = exp(1.6) -> 5.0;
  // full name, distance/direction changes, body and head relative to my head.
  EXPECT_TRUE(has(e, "((p \"R\" 5) 5 11 0 0 180 180)")) << see;
  // Right 6 behind within 3 m: (P); right 7 behind and far: not seen.
  EXPECT_TRUE(has(e, "((P) 2 180)")) << see;
  EXPECT_EQ(see.find("\"R\" 7"), std::string::npos);
  // One line: the right goal line, straight ahead.
  EXPECT_TRUE(has(e, "((l r) 62.8")) << see;
}

TEST(See, FarPlayersLoseTheirNumberAndTeam) {
  auto g = game_with(R"({"unum": 9, "control": "bot", "pos": [55, 0], "body": 180})", {0.0, 0.0});
  Rng rng(3);
  // 65 m away: beyond team_too_far_length 60, always "(p)".
  const auto e = entries(format_see(*g, 0, VisualParams{}, rng));
  EXPECT_TRUE(has(e, "((p) ")) << ::testing::PrintToString(e);
}

// The message is a protocol::SeeMessage printed by the library: it parses
// to one and prints back to the same bytes.
TEST(See, IsATypedProtocolMessage) {
  auto g = game_with(R"({"unum": 5, "control": "bot", "pos": [-5, 1], "body": 180},
                        {"unum": 6, "control": "bot", "pos": [-12, 0], "body": 90})",
                     {-8.0, 0.0});
  Rng rng(1);
  const std::string text = format_see(*g, 0, VisualParams{}, rng);
  std::string error;
  const auto m = protocol::parse_server_message(text, &error);
  ASSERT_TRUE(m) << error;
  const auto* see = std::get_if<protocol::SeeMessage>(&*m);
  ASSERT_NE(see, nullptr) << text;
  EXPECT_EQ(see->time, 0);
  EXPECT_EQ(see->objects.size(), entries(text).size());
  EXPECT_EQ(protocol::format_server_message(*m), text);
}

}  // namespace
}  // namespace icp::sim
