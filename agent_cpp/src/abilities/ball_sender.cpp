#include "icp/agent/abilities/ball_sender.hpp"

#include <cmath>
#include <limits>

#include "icp/agent/motion.hpp"

namespace icp::agent {
namespace {

/// How far short of the wanted acceleration a kick from `ball` (relative to
/// player `s`) falls: 0 if it can be given exactly.
double shortfall(const BodySim& s, const Vec2& ball, const Vec2& accel,
                 const protocol::ServerParams& sp) {
  const double can = std::min(sp.ball_accel_max, sp.max_power * kick_rate(s, ball, sp));
  return std::max(0.0, accel.norm() - can);
}

}  // namespace

AbilityStep BallSender::step(const WorldModel& wm, const Vec2& target, double end_speed) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  if (!me->kickable) return kicks_ > 0 ? AbilityStep::done() : AbilityStep::failed("not_kickable");
  const protocol::ServerParams& sp = wm.params();
  const BodySim s = BodySim::of(*me);
  const Vec2 ball = wm.ball().pos;
  const Vec2 ball_vel = wm.ball().vel;
  const Vec2 me_next = s.pos + s.vel;
  const double touch = sp.player_size + sp.ball_size + 0.05;

  auto wanted_from = [&](const Vec2& from) {
    return polar(first_speed_for((target - from).norm(), end_speed, sp),
                 direction_of(target - from));
  };
  const Vec2 wanted = wanted_from(ball);
  const KickPlan direct = kick_for_accel(s, ball, wanted - ball_vel, sp);
  const bool clear = (ball + wanted - me_next).norm() > touch;
  if ((direct.exact && clear) || kicks_ + 1 >= kMaxKicks) {
    ++kicks_;
    return AbilityStep::done(direct.command);
  }
  // Place the ball where the next kick can do it: ring points around the
  // player's next position, reachable by one exact kick now.
  BodySim next = s;
  next.pos = me_next;
  next.vel = s.vel * sp.player_decay;
  double best_cost = std::numeric_limits<double>::infinity();
  Vec2 best_q = Vec2::Zero();
  const double max_r = sp.kickable_distance() - 0.2;
  for (double r : {touch + 0.1, 0.5 * (touch + max_r), max_r}) {
    for (int a = 0; a < 24; ++a) {
      const Vec2 q = me_next + polar(r, me->body + 15.0 * a);
      const Vec2 v1 = q - ball;
      if (!kick_for_accel(s, ball, v1 - ball_vel, sp).exact) continue;
      const Vec2 wanted2 = wanted_from(q);
      const double cost = shortfall(next, q, wanted2 - v1 * sp.ball_decay, sp) +
                          ((q + wanted2 - (me_next + next.vel)).norm() > touch ? 0.0 : 10.0);
      if (cost < best_cost) {
        best_cost = cost;
        best_q = q;
      }
    }
  }
  const double direct_cost = shortfall(s, ball, wanted - ball_vel, sp) + (clear ? 0.0 : 10.0);
  if (!std::isfinite(best_cost) || best_cost >= direct_cost) {
    ++kicks_;
    return AbilityStep::done(direct.command);
  }
  ++kicks_;
  return AbilityStep::running(kick_for_accel(s, ball, (best_q - ball) - ball_vel, sp).command);
}

double DirectPass::end_speed_of(const std::string& mode) {
  if (mode == "slow" || mode == "pass_SLOW") return 0.6;
  if (mode == "normal" || mode == "pass_NORMAL") return 1.0;
  if (mode == "fast" || mode == "pass_FAST") return 1.6;
  return -1.0;
}

AbilityStep DirectPass::step(const WorldModel& wm) {
  const PlayerState* r = wm.find(receiver_);
  if (r == nullptr || receiver_ == wm.unum()) return AbilityStep::failed("unknown_receiver");
  // Where the receiver comes to rest if it does nothing.
  const Vec2 target = r->pos + r->vel / (1.0 - wm.params().player_decay);
  return sender_.step(wm, target, end_speed_);
}

Vec2 GoalShot::best_target(const WorldModel& wm) {
  const protocol::ServerParams& sp = wm.params();
  const Vec2 ball = wm.ball().pos;
  const double x = sp.half_length();
  const double half = sp.goal_width / 2.0 - 0.6;
  Vec2 best(x, 0.0);
  double best_score = -std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(half / 0.25);
  for (int i = -steps; i <= steps; ++i) {
    const double y = 0.25 * i;
    const Vec2 t(x, y);
    const Vec2 dir = (t - ball).normalized();
    const double len = (t - ball).norm();
    double score = 1e6;  // no opponent in the way
    for (const auto& p : wm.players()) {
      if (p.own_team) continue;
      const double along = std::clamp((p.pos - ball).dot(dir), 0.0, len);
      const double off = (p.pos - (ball + dir * along)).norm();
      // Cycles the ball needs to get there at full speed, and the opponent's reach by then.
      const double v = sp.ball_speed_max * 0.9;
      const double frac = along * (1.0 - sp.ball_decay) / v;
      const double cycles = frac < 1.0 ? std::log(1.0 - frac) / std::log(sp.ball_decay) : 1e9;
      const double reach = (p.goalie ? 2.0 : sp.kickable_distance()) + 1.0 * cycles;
      score = std::min(score, off - reach);
    }
    if (score > best_score + 1e-9 ||
        (std::abs(score - best_score) <= 1e-9 && std::abs(y) < std::abs(best.y()))) {
      best_score = score;
      best = t;
    }
  }
  return best;
}

AbilityStep GoalShot::step(const WorldModel& wm) {
  if (!chosen_) {
    target_ = best_target(wm);
    chosen_ = true;
  }
  return sender_.step(wm, target_, wm.params().ball_speed_max);
}

}  // namespace icp::agent
