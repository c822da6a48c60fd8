#include "icp/protocol/param_messages.hpp"

#include <cmath>
#include <optional>
#include <type_traits>
#include <string_view>

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/param_table.hpp"
#include "icp/protocol/rcssserver_param_lists.hpp"

namespace icp::protocol {
namespace {

void add(std::string& out, std::string_view name, std::string_view value) {
  out += '(';
  out += name;
  out += ' ';
  out += value;
  out += ')';
}
void add(std::string& out, std::string_view name, double value) {
  add(out, name, format_number(value));
}

/// An integer as rcssserver's streams print an int (never in exponent form).
std::string integer(double v) { return std::to_string(static_cast<long long>(std::llround(v))); }

/// This server's value of rcssserver's parameter `name`, when it has one:
/// a parameter it models (param_table) or one it fixes by design.
std::optional<std::string> our_server_value(const ServerParams& p, bool sync_mode,
                                            std::string_view name) {
  for (const ParamEntry& e : server_param_table()) {
    if (!e.announced || e.name != name) continue;
    return std::visit(
        [&](auto member) -> std::string {
          using T = std::remove_cvref_t<decltype(p.*member)>;
          if constexpr (std::is_same_v<T, double>) {
            return format_number(p.*member);
          } else {
            return integer(static_cast<double>(p.*member));
          }
        },
        e.member);
  }
  if (name == "half_time") return integer(p.half_time_cycles * p.simulator_step_ms / 1000.0);
  if (name == "synch_mode") return sync_mode ? "1" : "0";
  // Every player gets the full state, whichever side (SIM.md).
  if (name == "fullstate_l" || name == "fullstate_r") return "1";
  // Not played here (SIM.md, "Not covered"): said so rather than rcssserver's 1.
  if (name == "penalty_shoot_outs") return "0";
  return std::nullopt;
}

}  // namespace

std::string format_server_param(const ServerParams& p, bool sync_mode, double version) {
  std::string out = "(server_param ";
  for (const RcssParamDefault& d : rcssserver_server_params()) {
    if (d.version > version) continue;
    const auto ours = our_server_value(p, sync_mode, d.name);
    add(out, d.name, ours ? std::string_view(*ours) : d.value);
  }
  out += ')';
  return out;
}

std::string format_player_param(const PlayerParams& p) {
  const auto ours = [&](std::string_view name) -> std::optional<std::string> {
    if (name == "player_types") return integer(p.player_types);
    if (name == "subs_max") return integer(p.subs_max);
    if (name == "pt_max") return integer(p.pt_max);
    if (name == "random_seed") return integer(p.random_seed);
    if (name == "allow_mult_default_type") return integer(p.allow_mult_default_type);
    return std::nullopt;
  };
  std::string out = "(player_param ";
  for (const RcssParamDefault& d : rcssserver_player_params()) {
    const auto v = ours(d.name);
    add(out, d.name, v ? std::string_view(*v) : d.value);
  }
  out += ')';
  return out;
}

std::string format_player_type(const ServerParams& p, double version) {
  // rcssserver's HeteroPlayer::printParamsSExp, field by field and version by
  // version; the default type is built from the server parameters.
  std::string out = "(player_type ";
  add(out, "id", "0");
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
  if (version >= 14) {
    add(out, "kick_power_rate", p.kick_power_rate);
    add(out, "foul_detect_probability", p.foul_detect_probability);
    add(out, "catchable_area_l_stretch", 1.0);
  }
  if (version >= 18) {
    // The observation lengths of rcssserver 18's visual sensor: the field's
    // diagonal is the longest.
    const double diagonal = std::hypot(2.0 * p.half_length(), 2.0 * p.half_width());
    add(out, "unum_far_length", 20.0);
    add(out, "unum_too_far_length", 40.0);
    add(out, "team_far_length", diagonal);
    add(out, "team_too_far_length", diagonal);
    add(out, "player_max_observation_length", diagonal);
    add(out, "ball_vel_far_length", 20.0);
    add(out, "ball_vel_too_far_length", 40.0);
    add(out, "ball_max_observation_length", diagonal);
    add(out, "flag_chg_far_length", 20.0);
    add(out, "flag_chg_too_far_length", 40.0);
    add(out, "flag_max_observation_length", diagonal);
  }
  if (version >= 19) {
    add(out, "dist_noise_rate", 0.0125);
    add(out, "focus_dist_noise_rate", 0.0125);
    add(out, "land_dist_noise_rate", 0.00125);
    add(out, "land_focus_dist_noise_rate", 0.00125);
  }
  out += ')';
  return out;
}

}  // namespace icp::protocol
