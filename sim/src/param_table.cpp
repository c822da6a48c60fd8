#include "icp/sim/param_table.hpp"

#include "icp/sim/command_parser.hpp"

namespace icp::sim {

const std::vector<ParamEntry>& server_param_table() {
  using S = ServerParams;
  static const std::vector<ParamEntry> table = {
      {"ball_size", &S::ball_size},
      {"ball_decay", &S::ball_decay},
      {"ball_rand", &S::ball_rand},
      {"ball_speed_max", &S::ball_speed_max},
      {"ball_accel_max", &S::ball_accel_max},
      {"ball_weight", &S::ball_weight},
      {"player_size", &S::player_size},
      {"player_decay", &S::player_decay},
      {"player_rand", &S::player_rand},
      {"player_speed_max", &S::player_speed_max},
      {"player_accel_max", &S::player_accel_max},
      {"player_weight", &S::player_weight},
      {"inertia_moment", &S::inertia_moment},
      {"kickable_margin", &S::kickable_margin},
      {"kick_power_rate", &S::kick_power_rate},
      {"kick_rand", &S::kick_rand},
      {"maxpower", &S::max_power},
      {"minpower", &S::min_power},
      {"maxmoment", &S::max_moment},
      {"minmoment", &S::min_moment},
      {"maxneckmoment", &S::max_neck_moment},
      {"minneckmoment", &S::min_neck_moment},
      {"maxneckang", &S::max_neck_ang},
      {"minneckang", &S::min_neck_ang},
      {"dash_power_rate", &S::dash_power_rate},
      {"side_dash_rate", &S::side_dash_rate},
      {"back_dash_rate", &S::back_dash_rate},
      {"max_dash_power", &S::max_dash_power},
      {"min_dash_power", &S::min_dash_power},
      {"max_dash_angle", &S::max_dash_angle},
      {"min_dash_angle", &S::min_dash_angle},
      {"dash_angle_step", &S::dash_angle_step},
      {"stamina_max", &S::stamina_max},
      {"stamina_inc_max", &S::stamina_inc_max},
      {"stamina_capacity", &S::stamina_capacity},
      {"extra_stamina", &S::extra_stamina},
      {"recover_dec_thr", &S::recover_dec_thr},
      {"recover_dec", &S::recover_dec},
      {"recover_min", &S::recover_min},
      {"effort_dec_thr", &S::effort_dec_thr},
      {"effort_dec", &S::effort_dec},
      {"effort_inc_thr", &S::effort_inc_thr},
      {"effort_inc", &S::effort_inc},
      {"effort_min", &S::effort_min},
      {"effort_max", &S::effort_max},
      {"tackle_dist", &S::tackle_dist},
      {"tackle_back_dist", &S::tackle_back_dist},
      {"tackle_width", &S::tackle_width},
      {"tackle_exponent", &S::tackle_exponent},
      {"tackle_cycles", &S::tackle_cycles},
      {"tackle_power_rate", &S::tackle_power_rate},
      {"max_tackle_power", &S::max_tackle_power},
      {"max_back_tackle_power", &S::max_back_tackle_power},
      {"tackle_rand_factor", &S::tackle_rand_factor},
      {"catchable_area_l", &S::catchable_area_l},
      {"catchable_area_w", &S::catchable_area_w},
      {"catch_probability", &S::catch_probability},
      {"catch_ban_cycle", &S::catch_ban_cycle},
      {"goalie_max_moves", &S::goalie_max_moves},
      {"goal_width", &S::goal_width},
      {"corner_kick_margin", &S::corner_kick_margin},
      {"nr_normal_halfs", &S::nr_normal_halfs},
      {"simulator_step", &S::simulator_step_ms},
      {"synch_offset", &S::synch_offset_ms},
      {"drop_ball_time", &S::drop_ball_time},
      {"say_msg_size", &S::say_msg_size},
      {"audio_cut_dist", &S::audio_cut_dist},
      // this server's own parameters (scenario overrides only)
      {"half_time_cycles", &S::half_time_cycles, false},
      {"after_goal_cycles", &S::after_goal_cycles, false},
      {"synch_timeout_ms", &S::synch_timeout_ms, false},
      {"kick_off_clear_distance", &S::kick_off_clear_distance, false},
      {"pitch_margin", &S::pitch_margin, false},
      {"goal_post_radius", &S::goal_post_radius, false},
      {"physics_steps_per_cycle", &S::physics_steps_per_cycle, false},
      {"noise", &S::noise, false},
  };
  return table;
}

bool set_server_param(ServerParams& params, std::string_view name, double value) {
  for (const ParamEntry& e : server_param_table()) {
    if (e.name != name) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(params.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            params.*member = value != 0.0;
          } else if constexpr (std::is_same_v<T, int>) {
            params.*member = static_cast<int>(value);
          } else {
            params.*member = value;
          }
        },
        e.member);
    return true;
  }
  return false;
}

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
  add(out, "offside_active_area_size", 2.5);
  add(out, "use_offside", 0.0);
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
  add(out, "foul_detect_probability", 0.5);
  add(out, "catchable_area_l_stretch", 1.0);
  out += ')';
  return out;
}

}  // namespace icp::sim
