#include "icp/sim/scenario.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "icp/protocol/param_table.hpp"

namespace icp::sim {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw ScenarioError(origin + ": " + what);
}

/// An integer JSON number that fits an int (get<int>() would wrap 2^32 + 1 to 1).
bool is_int(const json& j) {
  if (j.is_number_unsigned()) {
    return j.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  }
  if (!j.is_number_integer()) return false;
  const auto v = j.get<std::int64_t>();
  return v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
}

/// obj[key] if it is a string, `dflt` if absent (json::value would throw type_error).
std::string string_or(const json& obj, const char* key, const std::string& dflt,
                      const std::string& origin, const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_string()) fail(origin, where + key + " must be a string");
  return obj[key].get<std::string>();
}

bool bool_or(const json& obj, const char* key, bool dflt, const std::string& origin,
             const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_boolean()) fail(origin, where + key + " must be true or false");
  return obj[key].get<bool>();
}

Eigen::Vector2d vec2(const json& j, const std::string& origin, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    fail(origin, where + " must be [x, y] (two numbers)");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

char side_of(const json& j, const std::string& origin, const std::string& where) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "l" || s == "left") return 'l';
    if (s == "r" || s == "right") return 'r';
  }
  fail(origin, where + " must be \"l\"/\"left\" or \"r\"/\"right\"");
}

PlayerRef player_ref(const json& j, const std::string& origin, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !is_int(j[1])) {
    fail(origin, where + " must be [\"l\"|\"r\", unum]");
  }
  PlayerRef r{side_of(j[0], origin, where), j[1].get<int>()};
  if (r.unum < 1 || r.unum > 11) fail(origin, where + ": unum must be 1..11");
  return r;
}

double number(const json& obj, const char* key, double dflt, const std::string& origin,
              const std::string& where) {
  if (!obj.contains(key)) return dflt;
  if (!obj[key].is_number()) fail(origin, where + "." + key + " must be a number");
  return obj[key].get<double>();
}

BotSpec bot_spec(const json& j, const std::string& origin, const std::string& where) {
  BotSpec b;
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    fail(origin, where + ".bot must be an object with a \"type\"");
  }
  const std::string type = j["type"].get<std::string>();
  if (type == "stand") {
    b.kind = BotSpec::Kind::Stand;
  } else if (type == "goto") {
    b.kind = BotSpec::Kind::GoTo;
    if (!j.contains("target")) fail(origin, where + ".bot: goto needs \"target\"");
    b.target = vec2(j["target"], origin, where + ".bot.target");
  } else if (type == "intercept") {
    b.kind = BotSpec::Kind::Intercept;
    if (j.contains("kick_to")) b.kick_to = vec2(j["kick_to"], origin, where + ".bot.kick_to");
    b.kick_power = number(j, "kick_power", 100.0, origin, where + ".bot");
    if (j.contains("press_distance")) {
      b.press_distance = number(j, "press_distance", 0.0, origin, where + ".bot");
    }
  } else if (type == "mark") {
    b.kind = BotSpec::Kind::Mark;
    if (!j.contains("player")) fail(origin, where + ".bot: mark needs \"player\"");
    const PlayerRef r = player_ref(j["player"], origin, where + ".bot.player");
    b.mark_side = r.side;
    b.mark_unum = r.unum;
    b.distance = number(j, "distance", 1.5, origin, where + ".bot");
  } else if (type == "block") {
    b.kind = BotSpec::Kind::Block;
    if (!j.contains("point")) fail(origin, where + ".bot: block needs \"point\"");
    b.target = vec2(j["point"], origin, where + ".bot.point");
    b.distance = number(j, "distance", 3.0, origin, where + ".bot");
    if (j.contains("from")) {
      const std::string from = j["from"].is_string() ? j["from"].get<std::string>() : "";
      if (from != "ball" && from != "point")
        fail(origin, where + ".bot.from must be \"ball\" or \"point\"");
      b.from_point = from == "point";
    }
  } else {
    fail(origin, where + ".bot.type '" + type + "' unknown (stand, goto, intercept, mark, block)");
  }
  return b;
}

Region region(const json& j, const std::string& origin, const std::string& where) {
  if (!j.is_object()) fail(origin, where + " must be an object");
  Region r;
  for (const auto& [key, val] : j.items()) {
    if (!val.is_number()) fail(origin, where + "." + key + " must be a number");
    const double v = val.get<double>();
    if (key == "x_min")
      r.x_min = v;
    else if (key == "x_max")
      r.x_max = v;
    else if (key == "y_min")
      r.y_min = v;
    else if (key == "y_max")
      r.y_max = v;
    else
      fail(origin, where + ": unknown key '" + key + "' (x_min, x_max, y_min, y_max)");
  }
  return r;
}

EndCondition end_condition(const json& j, const std::string& origin, const std::string& where) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    fail(origin, where + " must be an object with a \"type\"");
  }
  EndCondition c;
  const std::string type = j["type"].get<std::string>();
  if (type == "goal") {
    c.kind = EndCondition::Kind::Goal;
  } else if (type == "controlled") {
    c.kind = EndCondition::Kind::Controlled;
    if (!j.contains("player")) fail(origin, where + ": controlled needs \"player\"");
    c.player = player_ref(j["player"], origin, where + ".player");
    if (j.contains("region")) c.region = region(j["region"], origin, where + ".region");
    c.outcome = "controlled";
  } else if (type == "intercepted") {
    c.kind = EndCondition::Kind::Intercepted;
    if (!j.contains("team")) fail(origin, where + ": intercepted needs \"team\"");
    c.team = side_of(j["team"], origin, where + ".team");
    c.outcome = "intercepted";
  } else if (type == "play_mode") {
    c.kind = EndCondition::Kind::PlayModeIs;
    if (!j.contains("modes") || !j["modes"].is_array()) {
      fail(origin, where + ": play_mode needs \"modes\": [names]");
    }
    for (const auto& m : j["modes"]) {
      const auto pm =
          m.is_string() ? protocol::parse_play_mode(m.get<std::string>()) : std::nullopt;
      if (!pm) fail(origin, where + ".modes: unknown play mode " + m.dump());
      c.modes.push_back(*pm);
    }
    c.outcome = "play_mode";
  } else {
    fail(origin, where + ".type '" + type + "' unknown (goal, controlled, intercepted, play_mode)");
  }
  if (j.contains("after_touch_by")) {
    c.after_touch_by = player_ref(j["after_touch_by"], origin, where + ".after_touch_by");
  }
  if (j.contains("min_cycle")) {
    if (!is_int(j["min_cycle"])) fail(origin, where + ".min_cycle must be an integer");
    c.min_cycle = j["min_cycle"].get<int>();
  }
  if (j.contains("outcome")) {
    if (!j["outcome"].is_string()) fail(origin, where + ".outcome must be a string");
    c.outcome = j["outcome"].get<std::string>();
  }
  return c;
}

}  // namespace

bool Region::contains(const Eigen::Vector2d& p) const {
  return (!x_min || p.x() >= *x_min) && (!x_max || p.x() <= *x_max) &&
         (!y_min || p.y() >= *y_min) && (!y_max || p.y() <= *y_max);
}

namespace {

/// A scenario puts the ball and the players where a trainer's move may
/// (the field and its margin, at most the top speeds, with the scenario's
/// own parameters), so that a huge but finite number (1e308) never reaches
/// the physics: the same ranges the server holds its commands to.
void check_position(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel, double speed_max,
                    const protocol::ServerParams& p, const std::string& origin,
                    const std::string& where) {
  const double mx = p.half_length() + p.pitch_margin;
  const double my = p.half_width() + p.pitch_margin;
  if (!std::isfinite(pos.x()) || !std::isfinite(pos.y()) || std::fabs(pos.x()) > mx ||
      std::fabs(pos.y()) > my) {
    std::ostringstream msg;
    msg << where << ".pos [" << pos.x() << ", " << pos.y() << "] is outside the field and its margin ("
        << mx << " x " << my << ")";
    fail(origin, msg.str());
  }
  if (!std::isfinite(vel.x()) || !std::isfinite(vel.y()) || vel.norm() > speed_max) {
    std::ostringstream msg;
    msg << where << ".vel [" << vel.x() << ", " << vel.y() << "] is faster than " << speed_max;
    fail(origin, msg.str());
  }
}

void check_bounds(const Scenario& s, const std::string& origin) {
  protocol::ServerParams p;
  apply_param_overrides(s, p);
  check_position(s.ball_pos, s.ball_vel, p.ball_speed_max, p, origin, "ball");
  for (const SlotSpec& slot : s.slots) {
    check_position(slot.pos, slot.vel, p.player_speed_max, p, origin,
                   std::string("teams.") + (slot.side == 'l' ? "left" : "right") + " player " +
                       std::to_string(slot.unum));
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number beyond a double (1e400).
    fail(origin, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail(origin, "the top level must be an object");
  Scenario s;
  s.slots.clear();
  s.name = string_or(doc, "name", "scenario", origin, "");
  s.description = string_or(doc, "description", "", origin, "");
  if (doc.contains("play_mode")) {
    const auto pm = doc["play_mode"].is_string()
                        ? protocol::parse_play_mode(doc["play_mode"].get<std::string>())
                        : std::nullopt;
    if (!pm) fail(origin, "play_mode: unknown play mode " + doc["play_mode"].dump());
    s.start_mode = *pm;
  }
  if (doc.contains("cycle_limit")) {
    if (!is_int(doc["cycle_limit"]) || doc["cycle_limit"].get<int>() < 0) {
      fail(origin, "cycle_limit must be a non-negative integer");
    }
    s.cycle_limit = doc["cycle_limit"].get<int>();
  }
  if (doc.contains("auto_kick_off")) {
    if (!is_int(doc["auto_kick_off"]) || doc["auto_kick_off"].get<int>() < 0) {
      fail(origin, "auto_kick_off must be a non-negative integer");
    }
    s.auto_kick_off = doc["auto_kick_off"].get<int>();
  }
  if (doc.contains("ball")) {
    const json& b = doc["ball"];
    if (!b.is_object()) fail(origin, "ball must be an object {\"pos\": [x, y], \"vel\": [vx, vy]}");
    if (b.contains("pos")) s.ball_pos = vec2(b["pos"], origin, "ball.pos");
    if (b.contains("vel")) s.ball_vel = vec2(b["vel"], origin, "ball.vel");
  }
  if (doc.contains("params")) {
    if (!doc["params"].is_object()) fail(origin, "params must be an object of name: number");
    for (const auto& [k, v] : doc["params"].items()) {
      if (!v.is_number() && !v.is_boolean()) fail(origin, "params." + k + " must be a number");
      s.params.emplace_back(k, v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>());
    }
    protocol::ServerParams check;
    apply_param_overrides(s, check);
  }
  if (!doc.contains("teams") || !doc["teams"].is_object()) {
    fail(origin, "teams must be an object with \"left\" and/or \"right\"");
  }
  for (const auto& [key, team] : doc["teams"].items()) {
    const char side = side_of(json(key), origin, "teams key");
    const std::string where = "teams." + key;
    if (!team.is_object()) fail(origin, where + " must be an object");
    if (team.contains("name") && !team["name"].is_null()) {
      if (!team["name"].is_string()) fail(origin, where + ".name must be a string or null");
      s.team_names[side == 'l' ? 0 : 1] = team["name"].get<std::string>();
    }
    if (!team.contains("players") || !team["players"].is_array()) {
      fail(origin, where + ".players must be an array");
    }
    int n = 0;
    for (const auto& pj : team["players"]) {
      const std::string pw = where + ".players[" + std::to_string(n++) + "]";
      if (!pj.is_object()) fail(origin, pw + " must be an object");
      SlotSpec slot;
      slot.side = side;
      if (!pj.contains("unum") || !is_int(pj["unum"])) {
        fail(origin, pw + ".unum must be an integer 1..11");
      }
      slot.unum = pj["unum"].get<int>();
      if (slot.unum < 1 || slot.unum > 11) fail(origin, pw + ".unum must be 1..11");
      for (const SlotSpec& other : s.slots) {
        if (other.side == side && other.unum == slot.unum) {
          fail(origin, pw + ": unum " + std::to_string(slot.unum) + " used twice");
        }
      }
      slot.goalie = bool_or(pj, "goalie", false, origin, pw + ".");
      const std::string control = string_or(pj, "control", "bot", origin, pw + ".");
      if (control == "external") {
        slot.external = true;
      } else if (control == "bot") {
        slot.bot = pj.contains("bot") ? bot_spec(pj["bot"], origin, pw) : BotSpec{};
      } else {
        fail(origin, pw + ".control must be \"external\" or \"bot\"");
      }
      if (pj.contains("pos")) slot.pos = vec2(pj["pos"], origin, pw + ".pos");
      if (pj.contains("vel")) slot.vel = vec2(pj["vel"], origin, pw + ".vel");
      slot.body = number(pj, "body", side == 'l' ? 0.0 : 180.0, origin, pw);
      s.slots.push_back(slot);
    }
  }
  if (doc.contains("end")) {
    if (!doc["end"].is_array()) fail(origin, "end must be an array of conditions");
    int n = 0;
    for (const auto& c : doc["end"]) {
      s.end.push_back(end_condition(c, origin, "end[" + std::to_string(n++) + "]"));
    }
  }
  check_bounds(s, origin);
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open scenario file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scenario(buf.str(), path);
}

Scenario free_play_scenario() {
  Scenario s;
  s.name = "free_play";
  s.description = "11 external slots a side, as an empty rcssserver";
  for (const char side : {'l', 'r'}) {
    for (int unum = 1; unum <= 11; ++unum) {
      SlotSpec slot;
      slot.side = side;
      slot.unum = unum;
      slot.external = true;
      // rcssserver parks players that have not moved yet beside the field.
      slot.pos = {(side == 'l' ? -1.0 : 1.0) * unum * 3.0, -37.0};
      slot.body = side == 'l' ? 0.0 : 180.0;
      s.slots.push_back(slot);
    }
  }
  return s;
}

namespace {

/// The rules' parameters and the values they may take (rcssserver clamps
/// its probabilities to 0..1; a scenario asking for more is a mistake).
struct RuleRange {
  std::string_view name;
  double lo;
  double hi;
};
constexpr RuleRange kRuleRanges[] = {
    {"use_offside", 0.0, 1.0},
    {"back_passes", 0.0, 1.0},
    {"free_kick_faults", 0.0, 1.0},
    {"foul_detect_probability", 0.0, 1.0},
    {"red_card_probability", 0.0, 1.0},
    {"catch_probability", 0.0, 1.0},
    {"offside_active_area_size", 0.0, 1e9},
    {"offside_kick_margin", 0.0, 1e9},
    {"foul_cycles", 0.0, 1e9},
    {"catch_ban_cycle", 0.0, 1e9},
    {"foul_exponent", 1e-9, 1e9},
};

void check_rule_range(const std::string& name, double value) {
  for (const RuleRange& r : kRuleRanges) {
    if (r.name != name || (value >= r.lo && value <= r.hi)) continue;
    std::ostringstream msg;
    msg << "params: " << name << " must be ";
    if (r.hi >= 1e9) {
      msg << (r.lo > 0.0 ? "positive" : "at least 0");
    } else {
      msg << "within " << r.lo << ".." << r.hi;
    }
    msg << " (got " << value << ")";
    throw ScenarioError(msg.str());
  }
}

}  // namespace

void apply_param_overrides(const Scenario& scenario, protocol::ServerParams& params) {
  for (const auto& [name, value] : scenario.params) {
    if (!protocol::set_server_param(params, name, value)) {
      throw ScenarioError("params: unknown parameter '" + name + "'");
    }
    check_rule_range(name, value);
  }
}

}  // namespace icp::sim
