#include "icp/protocol/param_messages.hpp"

#include <string_view>

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/param_table.hpp"

namespace icp::protocol {
namespace {

void add(std::string& out, std::string_view name, const std::string& value) {
  out += '(';
  out += name;
  out += ' ';
  out += value;
  out += ')';
}
void add(std::string& out, std::string_view name, double value) {
  add(out, name, format_number(value));
}

}  // namespace

std::string format_server_param(const ServerParams& p, bool sync_mode) {
  std::string out = "(server_param ";
  for (const ParamEntry& e : server_param_table()) {
    if (!e.announced) continue;
    std::visit([&](auto member) { add(out, e.name, static_cast<double>(p.*member)); }, e.member);
  }
  add(out, "half_time", p.half_time_cycles * p.simulator_step_ms / 1000.0);
  add(out, "synch_mode", sync_mode ? 1.0 : 0.0);
  add(out, "fullstate_l", 1.0);
  add(out, "fullstate_r", 1.0);
  add(out, "visible_angle", 90.0);
  add(out, "visible_distance", 3.0);
  add(out, "quantize_step", 0.1);
  add(out, "quantize_step_l", 0.01);
  add(out, "slowness_on_top_for_left_team", 1.0);
  add(out, "slowness_on_top_for_right_team", 1.0);
  add(out, "send_step", 150.0);
  add(out, "sense_body_step", 100.0);
  add(out, "player_speed_max_min", p.player_speed_max);
  add(out, "hear_max", 1.0);
  add(out, "hear_inc", 1.0);
  add(out, "hear_decay", 1.0);
  add(out, "pen_taken_wait", 150.0);
  add(out, "penalty_shoot_outs", 0.0);
  add(out, "port", 6000.0);
  add(out, "coach_port", 6001.0);
  add(out, "olcoach_port", 6002.0);
  out += ')';
  return out;
}

std::string format_player_param(const PlayerParams& p) {
  std::string out = "(player_param ";
  add(out, "allow_mult_default_type", p.allow_mult_default_type);
  add(out, "dash_power_rate_delta_max", p.dash_power_rate_delta_max);
  add(out, "dash_power_rate_delta_min", p.dash_power_rate_delta_min);
  add(out, "effort_max_delta_factor", p.effort_max_delta_factor);
  add(out, "effort_min_delta_factor", p.effort_min_delta_factor);
  add(out, "extra_stamina_delta_max", p.extra_stamina_delta_max);
  add(out, "extra_stamina_delta_min", p.extra_stamina_delta_min);
  add(out, "inertia_moment_delta_factor", p.inertia_moment_delta_factor);
  add(out, "kick_rand_delta_factor", p.kick_rand_delta_factor);
  add(out, "kickable_margin_delta_max", p.kickable_margin_delta_max);
  add(out, "kickable_margin_delta_min", p.kickable_margin_delta_min);
  add(out, "new_dash_power_rate_delta_max", p.new_dash_power_rate_delta_max);
  add(out, "new_dash_power_rate_delta_min", p.new_dash_power_rate_delta_min);
  add(out, "new_stamina_inc_max_delta_factor", p.new_stamina_inc_max_delta_factor);
  add(out, "player_decay_delta_max", p.player_decay_delta_max);
  add(out, "player_decay_delta_min", p.player_decay_delta_min);
  add(out, "player_size_delta_factor", p.player_size_delta_factor);
  add(out, "player_speed_max_delta_max", p.player_speed_max_delta_max);
  add(out, "player_speed_max_delta_min", p.player_speed_max_delta_min);
  add(out, "player_types", p.player_types);
  add(out, "pt_max", p.pt_max);
  add(out, "random_seed", p.random_seed);
  add(out, "stamina_inc_max_delta_factor", p.stamina_inc_max_delta_factor);
  add(out, "subs_max", p.subs_max);
  out += ')';
  return out;
}

std::string format_player_type(const ServerParams& p) {
  std::string out = "(player_type ";
  add(out, "id", 0.0);
  add(out, "player_speed_max", p.player_speed_max);
  add(out, "stamina_inc_max", p.stamina_inc_max);
  add(out, "player_decay", p.player_decay);
  add(out, "inertia_moment", p.inertia_moment);
  add(out, "dash_power_rate", p.dash_power_rate);
  add(out, "player_size", p.player_size);
  add(out, "kickable_margin", p.kickable_margin);
  add(out, "kick_rand", p.kick_rand);
  add(out, "extra_stamina", p.extra_stamina);
  add(out, "effort_max", p.effort_max);
  add(out, "effort_min", p.effort_min);
  add(out, "kick_power_rate", p.kick_power_rate);
  add(out, "foul_detect_probability", p.foul_detect_probability);
  add(out, "catchable_area_l_stretch", 1.0);
  out += ')';
  return out;
}

}  // namespace icp::protocol
