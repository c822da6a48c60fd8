#include "icp/sim/bot.hpp"

#include <algorithm>
#include <cmath>

#include "icp/sim/player_actions.hpp"

namespace icp::sim {
namespace {

double angle_of(const Eigen::Vector2d& v) { return protocol::rad2deg(std::atan2(v.y(), v.x())); }

const PlayerState* find_player(const World& world, char side, int unum) {
  for (const PlayerState& p : world.players()) {
    if (p.side == side && p.unum == unum && p.enabled) return &p;
  }
  return nullptr;
}

std::optional<protocol::PlayerCommand> face(const protocol::ServerParams& sp, const PlayerState& p,
                                            const Eigen::Vector2d& point) {
  const double diff = normalize_angle(angle_of(point - p.pos) - p.body);
  if (std::fabs(diff) < 10.0 || (point - p.pos).norm() < 0.05) return std::nullopt;
  return protocol::TurnCmd{
      std::clamp(diff * (1.0 + sp.inertia_moment * p.vel.norm()), -180.0, 180.0)};
}

/// Kick so that the ball's velocity is cancelled: the ball stays at the bot's feet.
std::optional<protocol::PlayerCommand> stop_ball(const protocol::ServerParams& sp,
                                                 const PlayerState& p, const BallState& ball) {
  if (ball.vel.norm() < 0.05) return std::nullopt;
  if (auto k = kick_for_velocity(sp, p, ball, Eigen::Vector2d::Zero())) return *k;
  return std::nullopt;
}

}  // namespace

std::optional<protocol::KickCmd> kick_for_velocity(const protocol::ServerParams& sp,
                                                   const PlayerState& p, const BallState& ball,
                                                   const Eigen::Vector2d& desired) {
  if (!is_kickable(sp, p, ball)) return std::nullopt;
  const Eigen::Vector2d rel = ball.pos - p.pos;
  const double dir_diff = std::fabs(normalize_angle(angle_of(rel) - p.body));
  const double gap = std::max(0.0, rel.norm() - sp.player_size - sp.ball_size);
  const double rate =
      sp.kick_power_rate * (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * gap / sp.kickable_margin);
  if (rate <= 0.0) return std::nullopt;
  const Eigen::Vector2d accel = desired - ball.vel;
  const double power = std::min(sp.max_power, accel.norm() / rate);
  return protocol::KickCmd{power, normalize_angle(angle_of(accel) - p.body)};
}

std::optional<protocol::PlayerCommand> go_to_point(const protocol::ServerParams& sp,
                                                   const PlayerState& p,
                                                   const Eigen::Vector2d& target,
                                                   double tolerance) {
  const Eigen::Vector2d d = target - p.pos;
  const double dist = d.norm();
  if (dist <= tolerance) return std::nullopt;
  const double diff = normalize_angle(angle_of(d) - p.body);
  // Allowed heading error: the target stays within `tolerance` of the path.
  const double allowed = std::max(8.0, protocol::rad2deg(std::atan2(tolerance, dist)));
  if (std::fabs(diff) > allowed) {
    return protocol::TurnCmd{
        std::clamp(diff * (1.0 + sp.inertia_moment * p.vel.norm()), -180.0, 180.0)};
  }
  // Speed after this dash is about (v + a); slow down near the target.
  const double power = dist > 2.0 ? 100.0 : std::clamp(dist * 50.0, 10.0, 100.0);
  return protocol::DashCmd{power, 0.0};
}

std::pair<Eigen::Vector2d, int> interception_point(const protocol::ServerParams& sp,
                                                   const PlayerState& p, const BallState& ball) {
  Eigen::Vector2d bpos = ball.pos;
  Eigen::Vector2d bvel = ball.vel;
  const double reach = sp.kickable_distance() * 0.8;
  for (int k = 1; k <= 60; ++k) {
    bpos += bvel;
    bvel *= sp.ball_decay;
    const Eigen::Vector2d d = bpos - p.pos;
    const double dist = std::max(0.0, d.norm() - reach);
    const double turn_cost =
        std::fabs(normalize_angle(angle_of(d) - p.body)) > 20.0 && dist > 0.0 ? 1.0 : 0.0;
    if (dist <= (k - turn_cost) * sp.player_speed_max * 0.95) return {bpos, k};
  }
  return {bpos, 60};
}

std::optional<protocol::PlayerCommand> bot_command(const BotSpec& spec, const World& world,
                                                   std::size_t self, protocol::PlayMode mode,
                                                   bool may_kick) {
  const protocol::ServerParams& sp = world.params();
  const PlayerState& p = world.player(self);
  const BallState& ball = world.ball();
  if (!p.enabled) return std::nullopt;
  if (mode == protocol::PlayMode::BeforeKickOff || mode == protocol::PlayMode::GoalL ||
      mode == protocol::PlayMode::GoalR || mode == protocol::PlayMode::TimeOver ||
      mode == protocol::PlayMode::FirstHalfOver) {
    return face(sp, p, ball.pos);
  }
  // Any bot with the ball at its feet that may kick (a restart of its side,
  // a goalie after a catch, or a non-intercepting bot in play) clears it
  // towards the opponent goal; interceptors follow their own kick_to below.
  if (may_kick && is_kickable(sp, p, ball) &&
      (spec.kind != BotSpec::Kind::Intercept || !spec.kick_to)) {
    const bool restart = protocol::is_restart(mode) && protocol::play_mode_side(mode) == p.side;
    if (restart || spec.kind != BotSpec::Kind::Intercept) {
      const Eigen::Vector2d goal(p.side_sign() * sp.half_length(), 0.0);
      if (auto k =
              kick_for_velocity(sp, p, ball, (goal - ball.pos).normalized() * sp.ball_speed_max)) {
        return *k;
      }
    }
  }
  // A goalie catches whatever it can reach in its own penalty area.
  if (p.goalie && mode == protocol::PlayMode::PlayOn && p.catch_ban == 0) {
    const Eigen::Vector2d rel = ball.pos - p.pos;
    const double own_x = -p.side_sign() * sp.half_length();
    const bool in_area = std::fabs(ball.pos.x() - own_x) <= sp.penalty_area_length &&
                         std::fabs(ball.pos.y()) <= sp.penalty_area_width / 2.0;
    if (in_area && rel.norm() <= sp.catchable_area_l * 0.95) {
      return protocol::CatchCmd{normalize_angle(angle_of(rel) - p.body)};
    }
  }
  switch (spec.kind) {
    case BotSpec::Kind::Stand:
      return face(sp, p, ball.pos);
    case BotSpec::Kind::GoTo: {
      auto c = go_to_point(sp, p, spec.target, 0.5);
      return c ? c : face(sp, p, ball.pos);
    }
    case BotSpec::Kind::Intercept: {
      if (is_kickable(sp, p, ball)) {
        if (!may_kick) return std::nullopt;
        if (spec.kick_to) {
          const Eigen::Vector2d d = (*spec.kick_to - ball.pos).normalized();
          const double speed = sp.ball_speed_max * spec.kick_power / sp.max_power;
          if (auto k = kick_for_velocity(sp, p, ball, d * speed)) return *k;
          return std::nullopt;
        }
        return stop_ball(sp, p, ball);
      }
      if (protocol::is_restart(mode) && protocol::play_mode_side(mode) != p.side)
        return face(sp, p, ball.pos);
      if (spec.press_distance && ball.vel.norm() < 0.3) {
        bool opponent_holds = false;
        for (const PlayerState& o : world.players()) {
          if (o.enabled && o.side != p.side && is_kickable(sp, o, ball)) opponent_holds = true;
        }
        if (opponent_holds) {
          const Eigen::Vector2d own_goal(-p.side_sign() * sp.half_length(), 0.0);
          const Eigen::Vector2d d = (own_goal - ball.pos).normalized();
          auto c = go_to_point(sp, p, ball.pos + d * *spec.press_distance, 0.5);
          return c ? c : face(sp, p, ball.pos);
        }
      }
      const auto [point, cycles] = interception_point(sp, p, ball);
      (void)cycles;
      auto c = go_to_point(sp, p, point, 0.3);
      return c ? c : face(sp, p, ball.pos);
    }
    case BotSpec::Kind::Mark: {
      const PlayerState* m = find_player(world, spec.mark_side, spec.mark_unum);
      if (m == nullptr) return face(sp, p, ball.pos);
      const Eigen::Vector2d own_goal(-p.side_sign() * sp.half_length(), 0.0);
      Eigen::Vector2d d = own_goal - m->pos;
      if (d.norm() < 1e-6) d = Eigen::Vector2d(1.0, 0.0);
      auto c = go_to_point(sp, p, m->pos + d.normalized() * spec.distance, 0.5);
      return c ? c : face(sp, p, ball.pos);
    }
    case BotSpec::Kind::Block: {
      const Eigen::Vector2d d = spec.target - ball.pos;
      const double len = d.norm();
      Eigen::Vector2d target = ball.pos;
      if (len > 1e-6) {
        target = spec.from_point
                     ? Eigen::Vector2d(spec.target - d / len * std::min(spec.distance, len))
                     : Eigen::Vector2d(ball.pos + d / len * std::min(spec.distance, len));
      }
      auto c = go_to_point(sp, p, target, 0.5);
      return c ? c : face(sp, p, ball.pos);
    }
  }
  return std::nullopt;
}

}  // namespace icp::sim
