#include "icp/agent/abilities/fine.hpp"

#include <algorithm>

#include "icp/agent/geometry.hpp"

namespace icp::agent {

AbilityStep Kick::step(const WorldModel& wm) {
  if (!wm.self_kickable()) return AbilityStep::failed("not_kickable");
  const protocol::ServerParams& sp = wm.params();
  return AbilityStep::done(
      protocol::KickCmd{std::clamp(power_, sp.min_power, sp.max_power), normalize_angle(dir_)});
}

AbilityStep Dash::step(const WorldModel& wm) {
  const protocol::ServerParams& sp = wm.params();
  return AbilityStep::done(
      protocol::DashCmd{std::clamp(power_, sp.min_dash_power, sp.max_dash_power), 0.0});
}

AbilityStep Turn::step(const WorldModel& wm) {
  const protocol::ServerParams& sp = wm.params();
  return AbilityStep::done(protocol::TurnCmd{std::clamp(moment_, sp.min_moment, sp.max_moment)});
}

AbilityStep Move::step(const WorldModel& wm) {
  const protocol::ServerParams& sp = wm.params();
  const double mx = sp.half_length() + sp.pitch_margin;
  const double my = sp.half_width() + sp.pitch_margin;
  return AbilityStep::done(protocol::MoveCmd{std::clamp(x_, -mx, mx), std::clamp(y_, -my, my)});
}

}  // namespace icp::agent
