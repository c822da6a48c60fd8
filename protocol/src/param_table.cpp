#include "icp/protocol/param_table.hpp"

#include <type_traits>

#include "icp/protocol/number_format.hpp"

namespace icp::protocol {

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
      {"tackle_dist", &S::tackle_dist},
      {"tackle_back_dist", &S::tackle_back_dist},
      {"tackle_width", &S::tackle_width},
      {"tackle_exponent", &S::tackle_exponent},
      {"tackle_cycles", &S::tackle_cycles},
      {"tackle_power_rate", &S::tackle_power_rate},
      {"max_tackle_power", &S::max_tackle_power},
      {"max_back_tackle_power", &S::max_back_tackle_power},
      {"tackle_rand_factor", &S::tackle_rand_factor},
      {"foul_exponent", &S::foul_exponent},
      {"foul_cycles", &S::foul_cycles},
      {"foul_detect_probability", &S::foul_detect_probability},
      {"red_card_probability", &S::red_card_probability},
      {"catchable_area_l", &S::catchable_area_l},
      {"catchable_area_w", &S::catchable_area_w},
      {"catch_probability", &S::catch_probability},
      {"catch_ban_cycle", &S::catch_ban_cycle},
      {"goalie_max_moves", &S::goalie_max_moves},
      {"back_passes", &S::back_passes},
      {"goal_width", &S::goal_width},
      {"ckick_margin", &S::corner_kick_margin},
      {"nr_normal_halfs", &S::nr_normal_halfs},
      {"simulator_step", &S::simulator_step_ms},
      {"synch_offset", &S::synch_offset_ms},
      {"drop_ball_time", &S::drop_ball_time},
      {"use_offside", &S::use_offside},
      {"offside_active_area_size", &S::offside_active_area_size},
      {"offside_kick_margin", &S::offside_kick_margin},
      {"free_kick_faults", &S::free_kick_faults},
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
      // not rcssserver server parameters: effort_max is a player type's field;
      // corner_kick_margin is this server's old name of ckick_margin
      {"effort_max", &S::effort_max, false},
      {"corner_kick_margin", &S::corner_kick_margin, false},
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
            // A double beyond int's range is clamped (casting it is undefined).
            params.*member = saturating_int(value);
          } else {
            params.*member = value;
          }
        },
        e.member);
    return true;
  }
  return false;
}

int apply_server_param(ServerParams& params, const SExp& server_param) {
  int taken = 0;
  for (const SExp& item : server_param.items) {
    const SExp* value = item.at(1);
    const auto number = value ? value->number() : std::nullopt;
    if (item.head().empty() || !number) continue;
    for (const ParamEntry& e : server_param_table()) {
      if (e.announced && e.name == item.head()) {
        set_server_param(params, e.name, *number);
        ++taken;
      }
    }
  }
  return taken;
}

}  // namespace icp::protocol
