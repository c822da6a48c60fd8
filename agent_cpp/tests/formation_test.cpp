// Formation files: the inverse-distance interpolation and the refusal of
// bad files, naming the key and the reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "icp/agent/formation.hpp"

using icp::agent::Formation;
using icp::agent::FormationError;
using icp::agent::Vec2;
using nlohmann::json;

namespace {

json positions(double x, double y) {
  json p = json::array();
  for (int i = 0; i < 11; ++i) p.push_back({x - i, y + i});
  return p;
}

/// Two samples: the ball at (-10, 0) puts player k at (-20 - k, k), at (10, 0) at (0 - k, 10 + k).
json two_samples() {
  return {{"name", "test"},
          {"kick_off", positions(-30, 0)},
          {"samples",
           {{{"ball", {-10, 0}}, {"players", positions(-20, 0)}},
            {{"ball", {10, 0}}, {"players", positions(0, 10)}}}}};
}

std::string refusal(const json& j) {
  try {
    Formation::parse(j.dump(), "f.json");
  } catch (const FormationError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Formation, ExactAtTheSamplesAndWeightedByInverseSquaredDistance) {
  const Formation f = Formation::parse(two_samples().dump(), "f.json");
  EXPECT_EQ(f.name(), "test");
  EXPECT_TRUE(f.home(1, {-10, 0}).isApprox(Vec2(-20, 0)));
  EXPECT_TRUE(f.home(3, {10, 0}).isApprox(Vec2(-2, 12)));
  // Half way: the mean of the two.
  EXPECT_TRUE(f.home(1, {0, 0}).isApprox(Vec2(-10, 5)));
  // At (5, 0) the weights are 1/15^2 and 1/5^2: (P0 + 9 P1) / 10.
  const Vec2 p0(-21, 1), p1(-1, 11);
  EXPECT_TRUE(f.home(2, {5, 0}).isApprox((p0 + 9 * p1) / 10, 1e-12));
  EXPECT_TRUE(f.kick_off_position(11).isApprox(Vec2(-40, 10)));
  EXPECT_THROW((void)f.home(12, {0, 0}), std::out_of_range);
}

TEST(Formation, TheShippedFormationsLoadAndStayOnTheField) {
  for (const char* file : {"442.json", "433.json"}) {
    const Formation f = Formation::load(std::string(ICP_FORMATION_DIR) + "/" + file);
    EXPECT_GE(f.samples().size(), 9u) << file;
    for (int u = 1; u <= 11; ++u) {
      EXPECT_LE(f.kick_off_position(u).x(), 0.0) << file << " " << u;
      for (double bx = -50; bx <= 50; bx += 12.5)
        for (double by = -30; by <= 30; by += 15) {
          const Vec2 h = f.home(u, {bx, by});
          EXPECT_LE(std::fabs(h.x()), 52.5) << file;
          EXPECT_LE(std::fabs(h.y()), 34.0) << file;
        }
    }
    // The team moves up with the ball.
    EXPECT_GT(f.home(7, {40, 0}).x(), f.home(7, {-40, 0}).x() + 20) << file;
  }
  const Formation f442 = Formation::load(std::string(ICP_FORMATION_DIR) + "/442.json");
  const Formation f433 = Formation::load(std::string(ICP_FORMATION_DIR) + "/433.json");
  EXPECT_EQ(f442.name(), "4-4-2");
  EXPECT_EQ(f433.name(), "4-3-3");
  EXPECT_FALSE(f442.home(9, {0, 0}).isApprox(f433.home(9, {0, 0})));
}

TEST(Formation, BadFilesAreRefusedWithTheKeyAndTheReason) {
  EXPECT_NE(refusal(json::array()).find("f.json: must be a JSON object"), std::string::npos);
  try {
    Formation::parse("{\n  \"name\": \"x\",\n  \"kick_off\": [1,\n}", "f.json");
    FAIL() << "accepted";
  } catch (const FormationError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
  }
  json j = two_samples();
  j["kick_off"].erase(10);
  EXPECT_NE(refusal(j).find("kick_off must be a list of 11 points [x, y] (players 1..11), not 10 entries"),
            std::string::npos)
      << refusal(j);
  j = two_samples();
  j["samples"][1]["players"][4] = {60, 0};
  EXPECT_NE(refusal(j).find("f.json: samples[1].players[4]: x = 60 is off the field"),
            std::string::npos)
      << refusal(j);
  j = two_samples();
  j["samples"][0]["ball"] = {"a", 0};
  EXPECT_NE(refusal(j).find("samples[0].ball must be [x, y] (two numbers)"), std::string::npos);
  j = two_samples();
  j["kick_off"][3] = {5, 0};
  EXPECT_NE(refusal(j).find("kick_off[3]: x = 5 is in the opponents' half"), std::string::npos);
  j = two_samples();
  j["samples"][1]["ball"] = {-10, 0};
  EXPECT_NE(refusal(j).find("samples[1].ball: the same ball position as samples[0]"),
            std::string::npos);
  j = two_samples();
  j["sample"] = json::array();
  EXPECT_NE(refusal(j).find("unknown key 'sample'"), std::string::npos);
  j = two_samples();
  j["samples"] = json::array();
  EXPECT_NE(refusal(j).find("samples must be a non-empty list"), std::string::npos);
  j = two_samples();
  j["method"] = "delaunay";
  EXPECT_NE(refusal(j).find("method must be \"inverse_distance\""), std::string::npos);
  j = two_samples();
  j.erase("name");
  EXPECT_NE(refusal(j).find("name must be a string"), std::string::npos);
  EXPECT_THROW(Formation::load("/nonexistent/f.json"), FormationError);
}
