#include "icp/agent/motion.hpp"

#include <algorithm>
#include <cmath>

namespace icp::agent {

void simulate(BodySim& s, const BodyCommand& c, const protocol::ServerParams& sp) {
  Vec2 accel = Vec2::Zero();
  if (const auto* dash = std::get_if<protocol::DashCmd>(&c)) {
    const double power = std::clamp(dash->power, sp.min_power, sp.max_power);
    const double dir_rate = power >= 0 ? 1.0 : 0.7;  // backward dashes are weaker
    accel = polar(std::abs(power) * s.effort * sp.dash_power_rate * dir_rate,
                  power >= 0 ? s.body : s.body + 180.0);
    if (accel.norm() > sp.player_accel_max) accel *= sp.player_accel_max / accel.norm();
  } else if (const auto* turn = std::get_if<protocol::TurnCmd>(&c)) {
    const double moment = std::clamp(turn->moment, sp.min_moment, sp.max_moment);
    s.body = normalize_angle(s.body + moment / (1.0 + sp.inertia_moment * s.vel.norm()));
  }
  s.vel += accel;
  if (s.vel.norm() > sp.player_speed_max) s.vel *= sp.player_speed_max / s.vel.norm();
  s.pos += s.vel;
  s.vel *= sp.player_decay;
}

double turn_moment_for(double angle, double speed, const protocol::ServerParams& sp) {
  return std::clamp(angle * (1.0 + sp.inertia_moment * speed), sp.min_moment, sp.max_moment);
}

double kick_rate(const BodySim& p, const Vec2& ball, const protocol::ServerParams& sp) {
  const Vec2 rel = ball - p.pos;
  const double dir_diff = std::abs(normalize_angle(direction_of(rel) - p.body));
  const double edge = std::max(0.0, rel.norm() - sp.player_size - sp.ball_size);
  const double factor = 1.0 - 0.25 * dir_diff / 180.0 - 0.25 * edge / sp.kickable_margin;
  return sp.kick_power_rate * std::max(0.0, factor);
}

KickPlan kick_for_accel(const BodySim& p, const Vec2& ball, const Vec2& accel,
                        const protocol::ServerParams& sp) {
  KickPlan plan;
  const double rate = kick_rate(p, ball, sp);
  const double wanted = std::min(accel.norm(), sp.ball_accel_max);
  double power = rate > 0 ? wanted / rate : sp.max_power;
  plan.exact = rate > 0 && power <= sp.max_power + 1e-9 && accel.norm() <= sp.ball_accel_max + 1e-9;
  power = std::min(power, sp.max_power);
  plan.command = protocol::KickCmd{power, normalize_angle(direction_of(accel) - p.body)};
  return plan;
}

double first_speed_for(double distance, double end_speed, const protocol::ServerParams& sp) {
  return std::min(sp.ball_speed_max, end_speed + distance * (1.0 - sp.ball_decay));
}

BodyCommand go_to_step(const BodySim& s, const Vec2& target, double stop_radius,
                       const protocol::ServerParams& sp) {
  const Vec2 to = target - s.pos;
  const double dist = to.norm();
  if (dist <= stop_radius) return BodyCommand{};
  const double angle = normalize_angle(direction_of(to) - s.body);
  // Accept the heading if the straight line passes within half the stop radius.
  const double tolerance =
      std::max(3.0, rad2deg(std::asin(std::min(1.0, 0.5 * stop_radius / dist))));
  if (std::abs(angle) > tolerance)
    return protocol::TurnCmd{turn_moment_for(angle, s.vel.norm(), sp)};
  const Vec2 heading = polar(1.0, s.body);
  const double along = to.dot(heading);
  const double vel_along = s.vel.dot(heading);
  const double needed = (along - vel_along) / (s.effort * sp.dash_power_rate);
  return protocol::DashCmd{std::clamp(needed, 0.0, sp.max_power), 0.0};
}

std::optional<Interception> predict_interception(const WorldModel& wm, const PlayerState& p,
                                                 double radius, int horizon) {
  const protocol::ServerParams& sp = wm.params();
  const double stop = std::max(0.1, radius - 0.3);
  for (int k = 0; k <= horizon; ++k) {
    const Vec2 ball = wm.ball_pos_in(k);
    BodySim s = BodySim::of(p);
    for (int c = 0; c < k; ++c) simulate(s, go_to_step(s, ball, stop, sp), sp);
    if ((s.pos - ball).norm() <= radius) return Interception{k, ball};
  }
  return std::nullopt;
}

}  // namespace icp::agent
