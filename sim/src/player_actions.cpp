#include "icp/sim/player_actions.hpp"

#include <algorithm>
#include <cmath>

namespace icp::sim {
using protocol::deg2rad;
using protocol::polar;
using protocol::rad2deg;

bool is_kickable(const protocol::ServerParams& sp, const PlayerState& player,
                 const BallState& ball) {
  return (ball.pos - player.pos).norm() <= sp.kickable_distance();
}

Eigen::Vector2d kick_acceleration(const protocol::ServerParams& sp, const PlayerState& player,
                                  const BallState& ball, double power, double dir, Rng* rng) {
  if (!is_kickable(sp, player, ball)) return {0.0, 0.0};
  power = std::clamp(power, sp.min_power, sp.max_power);
  dir = std::clamp(dir, sp.min_moment, sp.max_moment);
  const Eigen::Vector2d rel = ball.pos - player.pos;
  const double ball_dir = rad2deg(std::atan2(rel.y(), rel.x()));
  const double dir_diff = std::fabs(normalize_angle(ball_dir - player.body));
  const double gap = std::max(0.0, rel.norm() - sp.player_size - sp.ball_size);
  const double eff = power * sp.kick_power_rate *
                     (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * gap / sp.kickable_margin);
  Eigen::Vector2d accel = polar(eff, normalize_angle(player.body + dir));
  if (rng != nullptr && sp.noise) {
    const double power_rand = sp.kick_rand * std::fabs(eff) * std::fabs(power) / sp.max_power;
    const double speed_rand = sp.kick_rand * ball.vel.norm();
    const double max_rand = power_rand + speed_rand;
    const double r = rng->uniform(0.0, max_rand);
    const double th = rng->uniform(-180.0, 180.0);
    accel += polar(r, th);
  }
  return accel;
}

Eigen::Vector2d dash_acceleration(const protocol::ServerParams& sp, PlayerState& player,
                                  double power, double dir) {
  power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  const bool back = power < 0.0;
  double need = back ? -2.0 * power : power;
  need = std::min(need, player.stamina + sp.extra_stamina);
  player.stamina = std::max(0.0, player.stamina - need);
  power = back ? need / -2.0 : need;

  dir = std::clamp(dir, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step > 0.0) dir = sp.dash_angle_step * std::round(dir / sp.dash_angle_step);
  const double a = std::fabs(dir);
  double dir_rate = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) *
                                                       (1.0 - (a - 90.0) / 90.0)
                             : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  dir_rate = std::clamp(dir_rate, 0.0, 1.0);
  const double eff = std::fabs(player.effort * power * dir_rate * sp.dash_power_rate);
  const double heading = normalize_angle(player.body + dir + (back ? 180.0 : 0.0));
  return polar(eff, heading);
}

double turn_angle(const protocol::ServerParams& sp, const PlayerState& player, double moment,
                  Rng* rng) {
  moment = std::clamp(moment, sp.min_moment, sp.max_moment);
  double noise = 0.0;
  if (rng != nullptr && sp.noise) noise = rng->uniform(-sp.player_rand, sp.player_rand);
  return (1.0 + noise) * moment / (1.0 + sp.inertia_moment * player.vel.norm());
}

void update_stamina(const protocol::ServerParams& sp, PlayerState& p) {
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max && p.recovery > sp.recover_min) {
    p.recovery = std::max(sp.recover_min, p.recovery - sp.recover_dec);
  }
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max && p.effort > sp.effort_min) {
    p.effort = std::max(sp.effort_min, p.effort - sp.effort_dec);
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max && p.effort < sp.effort_max) {
    p.effort = std::min(sp.effort_max, p.effort + sp.effort_inc);
  }
  double inc = std::min(p.recovery * sp.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0) {
    inc = std::min(inc, p.capacity);
    p.capacity = std::max(0.0, p.capacity - inc);
  }
  p.stamina = std::min(sp.stamina_max, p.stamina + std::max(0.0, inc));
}

double tackle_fail_probability(const protocol::ServerParams& sp, const PlayerState& player,
                               const BallState& ball) {
  const Eigen::Vector2d rel = ball.pos - player.pos;
  const double th = -deg2rad(player.body);
  const double x = rel.x() * std::cos(th) - rel.y() * std::sin(th);
  const double y = rel.x() * std::sin(th) + rel.y() * std::cos(th);
  const double reach = x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(reach) <= 1.0e-5) return 1.0;
  return std::pow(std::fabs(x) / reach, sp.tackle_exponent) +
         std::pow(std::fabs(y) / sp.tackle_width, sp.tackle_exponent);
}

Eigen::Vector2d tackle_acceleration(const protocol::ServerParams& sp, const PlayerState& player,
                                    const BallState& ball, double angle, double fail_prob,
                                    Rng* rng) {
  angle = std::clamp(angle, sp.min_moment, sp.max_moment);
  const Eigen::Vector2d rel = ball.pos - player.pos;
  const double ball_dir =
      std::fabs(normalize_angle(rad2deg(std::atan2(rel.y(), rel.x())) - player.body));
  double eff = (sp.max_back_tackle_power + (sp.max_tackle_power - sp.max_back_tackle_power) *
                                               (1.0 - std::fabs(angle) / 180.0)) *
               sp.tackle_power_rate;
  eff *= 1.0 - 0.5 * ball_dir / 180.0;
  Eigen::Vector2d accel = polar(eff, normalize_angle(player.body + angle));
  if (rng != nullptr && sp.noise) {
    const double pos_rate = 0.5 + 0.5 * (1.0 - fail_prob);
    const double speed_rate = 0.5 + 0.5 * ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay);
    const double max_rand = sp.kick_rand * sp.tackle_rand_factor * (pos_rate + speed_rate);
    const double r = rng->uniform(0.0, max_rand);
    accel += polar(r, rng->uniform(-180.0, 180.0));
  }
  return accel;
}

bool in_catch_area(const protocol::ServerParams& sp, const PlayerState& player,
                   const BallState& ball, double dir) {
  const Eigen::Vector2d rel = ball.pos - player.pos;
  const double th = -deg2rad(normalize_angle(player.body + dir));
  const double x = rel.x() * std::cos(th) - rel.y() * std::sin(th);
  const double y = rel.x() * std::sin(th) + rel.y() * std::cos(th);
  return x >= 0.0 && x <= sp.catchable_area_l && std::fabs(y) <= sp.catchable_area_w / 2.0;
}

}  // namespace icp::sim
