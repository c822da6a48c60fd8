#include "icp/agent/formation.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace icp::agent {
namespace {

using nlohmann::json;

// The field of rcssserver's defaults (pitch 105 x 68): a home position
// outside it is a typo, not a tactic.
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw FormationError(origin + ": " + what);
}

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Vec2 point(const json& j, const std::string& origin, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(origin, where + " must be [x, y] (two numbers), not " + j.dump());
  const Vec2 p(j[0].get<double>(), j[1].get<double>());
  if (!std::isfinite(p.x()) || std::fabs(p.x()) > kHalfLength)
    fail(origin, where + ": x = " + show(p.x()) + " is off the field (|x| <= 52.5)");
  if (!std::isfinite(p.y()) || std::fabs(p.y()) > kHalfWidth)
    fail(origin, where + ": y = " + show(p.y()) + " is off the field (|y| <= 34)");
  return p;
}

Formation::Positions positions(const json& j, const std::string& origin, const std::string& where) {
  if (!j.is_array() || j.size() != Formation::kPlayers)
    fail(origin, where + " must be a list of 11 points [x, y] (players 1..11), not " +
                     (j.is_array() ? std::to_string(j.size()) + " entries" : j.dump()));
  Formation::Positions out{};
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = point(j[i], origin, where + "[" + std::to_string(i) + "]");
  return out;
}

void only_keys(const json& j, std::initializer_list<const char*> keys, const std::string& origin,
               const std::string& where) {
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    std::string list;
    for (const char* k : keys) {
      known = known || key == k;
      list += (list.empty() ? "" : ", ") + std::string(k);
    }
    if (!known) fail(origin, where + "unknown key '" + key + "' (" + list + ")");
  }
}

}  // namespace

Formation Formation::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

Formation Formation::parse(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(origin, std::string("not valid JSON: ") + e.what());  // names the line and column
  }
  if (!j.is_object()) fail(origin, "must be a JSON object");
  only_keys(j, {"name", "description", "method", "kick_off", "samples"}, origin, "");
  Formation f;
  if (!j.contains("name") || !j["name"].is_string()) fail(origin, "name must be a string");
  f.name_ = j["name"].get<std::string>();
  if (j.contains("description") && !j["description"].is_string())
    fail(origin, "description must be a string");
  // One method for now; the key is there so a file says what it assumes.
  if (j.contains("method") && j["method"] != "inverse_distance")
    fail(origin, "method must be \"inverse_distance\" (the only one), not " + j["method"].dump());
  if (!j.contains("kick_off")) fail(origin, "kick_off is missing (11 positions before a kick-off)");
  f.kick_off_ = positions(j["kick_off"], origin, "kick_off");
  for (std::size_t i = 0; i < f.kick_off_.size(); ++i)
    if (f.kick_off_[i].x() > 0)
      fail(origin, "kick_off[" + std::to_string(i) + "]: x = " + show(f.kick_off_[i].x()) +
                       " is in the opponents' half (a kick-off position has x <= 0)");
  if (!j.contains("samples") || !j["samples"].is_array() || j["samples"].empty())
    fail(origin, "samples must be a non-empty list of {\"ball\": [x, y], \"players\": [...]}");
  const json& samples = j["samples"];
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const std::string where = "samples[" + std::to_string(s) + "]";
    const json& sj = samples[s];
    if (!sj.is_object()) fail(origin, where + " must be an object {\"ball\", \"players\"}");
    only_keys(sj, {"ball", "players"}, origin, where + ": ");
    if (!sj.contains("ball")) fail(origin, where + ".ball is missing");
    if (!sj.contains("players")) fail(origin, where + ".players is missing");
    Sample sample{point(sj["ball"], origin, where + ".ball"),
                  positions(sj["players"], origin, where + ".players")};
    for (std::size_t t = 0; t < f.samples_.size(); ++t)
      if ((f.samples_[t].ball - sample.ball).norm() < 1e-6)
        fail(origin, where + ".ball: the same ball position as samples[" + std::to_string(t) +
                         "] (each sample needs its own)");
    f.samples_.push_back(sample);
  }
  return f;
}

Vec2 Formation::kick_off_position(int unum) const {
  if (unum < 1 || unum > kPlayers) throw std::out_of_range("formation: unum must be 1..11");
  return kick_off_[static_cast<std::size_t>(unum - 1)];
}

Vec2 Formation::home(int unum, const Vec2& ball) const {
  if (unum < 1 || unum > kPlayers) throw std::out_of_range("formation: unum must be 1..11");
  const auto k = static_cast<std::size_t>(unum - 1);
  Vec2 sum = Vec2::Zero();
  double weights = 0;
  for (const Sample& s : samples_) {
    const double d = (ball - s.ball).norm();
    if (d < 1e-6) return s.players[k];  // the weight would be infinite
    const double w = 1.0 / std::pow(d, kPower);
    sum += w * s.players[k];
    weights += w;
  }
  return sum / weights;
}

}  // namespace icp::agent
