// libFuzzer harness for the scenario loader (parse_scenario, the JSON that
// sim/scenarios/*.json and --scenario hold): any input must come back as a
// Scenario or as a ScenarioError naming the problem, never as another
// exception, a crash, undefined behaviour or a leak; and what it accepts
// must be a scenario the server can run (finite numbers, unums 1..11,
// non-negative cycles, known parameters). Built and run by
// tests/sim/test_fuzz_scenario.sh.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "icp/protocol/server_params.hpp"
#include "icp/sim/scenario.hpp"

namespace {

void check_finite(double v) {
  if (!std::isfinite(v)) __builtin_trap();
}

void check_finite(const Eigen::Vector2d& v) {
  check_finite(v.x());
  check_finite(v.y());
}

void check_player(char side, int unum) {
  if ((side != 'l' && side != 'r') || unum < 1 || unum > 11) __builtin_trap();
}

void check_accepted(const icp::sim::Scenario& s) {
  if (s.cycle_limit < 0 || s.auto_kick_off < 0) __builtin_trap();
  check_finite(s.ball_pos);
  check_finite(s.ball_vel);
  for (const auto& slot : s.slots) {
    check_player(slot.side, slot.unum);
    check_finite(slot.pos);
    check_finite(slot.vel);
    check_finite(slot.body);
    check_finite(slot.bot.target);
    check_finite(slot.bot.distance);
    check_finite(slot.bot.kick_power);
    if (slot.bot.kick_to) check_finite(*slot.bot.kick_to);
    if (slot.bot.press_distance) check_finite(*slot.bot.press_distance);
    if (slot.bot.kind == icp::sim::BotSpec::Kind::Mark) {
      check_player(slot.bot.mark_side, slot.bot.mark_unum);
    }
  }
  for (const auto& c : s.end) {
    if (c.kind == icp::sim::EndCondition::Kind::Controlled) {
      check_player(c.player.side, c.player.unum);
    }
    if (c.after_touch_by) check_player(c.after_touch_by->side, c.after_touch_by->unum);
    for (const auto& bound : {c.region.x_min, c.region.x_max, c.region.y_min, c.region.y_max}) {
      if (bound) check_finite(*bound);
    }
  }
  // The loader checked the overrides: applying them again must not throw.
  icp::protocol::ServerParams params;
  icp::sim::apply_param_overrides(s, params);
  for (const auto& [name, value] : s.params) check_finite(value);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Anything but a ScenarioError escapes and libFuzzer reports it.
  try {
    check_accepted(icp::sim::parse_scenario(text, "fuzz"));
  } catch (const icp::sim::ScenarioError& e) {
    // A refusal names where it came from.
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
