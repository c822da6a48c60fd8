#include "icp/agent/abilities/coarse.hpp"

#include <limits>

#include "icp/agent/motion.hpp"

namespace icp::agent {
namespace {

/// Radius the interception planner aims at: just inside the kickable distance.
double control_radius(const protocol::ServerParams& sp) { return sp.kickable_distance() - 0.03; }

/// One cycle of running to the interception point (also the plan's step).
std::optional<BodyCommand> intercept_step(const WorldModel& wm, const PlayerState& me,
                                          int* cycles) {
  const protocol::ServerParams& sp = wm.params();
  const double radius = control_radius(sp);
  const auto plan = predict_interception(wm, me, radius, Intercept::kHorizon);
  if (!plan) return std::nullopt;
  if (cycles) *cycles = plan->cycles;
  return go_to_step(BodySim::of(me), plan->point, std::max(0.1, radius - 0.3), sp);
}

bool opponent_controls(const WorldModel& wm) {
  const PlayerState* owner = wm.ball_owner();
  return owner != nullptr && !owner->own_team;
}

}  // namespace

AbilityStep Intercept::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  if (me->kickable) {
    if (predicted_cycle_ < 0) predicted_cycle_ = wm.cycle();
    return AbilityStep::done();
  }
  if (++steps_ > 150) return AbilityStep::failed("timeout");
  int cycles = 0;
  const auto c = intercept_step(wm, *me, &cycles);
  if (!c) return AbilityStep::failed("unreachable");
  if (predicted_cycle_ < 0) predicted_cycle_ = wm.cycle() + cycles;
  return AbilityStep::running(*c);
}

AbilityStep MoveToPos::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  if ((me->pos - p_).norm() <= tolerance_) return AbilityStep::done();
  if (++steps_ > 300) return AbilityStep::failed("timeout");
  return AbilityStep::running(go_to_step(BodySim::of(*me), p_, 0.5 * tolerance_, wm.params()));
}

AbilityStep Dribble::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  if (++steps_ > 400) return AbilityStep::failed("timeout");
  const Vec2 ball = wm.ball().pos;
  if (me->kickable) {
    if ((ball - target_).norm() <= 1.5) return AbilityStep::done();
    if (!kicking_) {
      touch_ = BallSender();
      kicking_ = true;
    }
    const Vec2 to = target_ - ball;
    const Vec2 aim = to.norm() <= 6.0 ? target_ : Vec2(ball + to.normalized() * 6.0);
    const double end = to.norm() <= 6.0 ? 0.0 : 0.2;
    AbilityStep s = touch_.step(wm, aim, end);
    if (s.status == AbilityStep::kFailed) return s;
    if (s.status == AbilityStep::kDone) kicking_ = false;
    return AbilityStep::running(s.command);
  }
  kicking_ = false;
  if (opponent_controls(wm)) return AbilityStep::failed("ball_lost");
  const auto c = intercept_step(wm, *me, nullptr);
  if (!c) return AbilityStep::failed("ball_lost");
  return AbilityStep::running(*c);
}

AbilityStep ReceivePass::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  if (me->kickable) {
    if (wm.ball().vel.norm() < 0.15) return AbilityStep::done();
    const KickPlan stop =
        kick_for_accel(BodySim::of(*me), wm.ball().pos, -wm.ball().vel, wm.params());
    return AbilityStep::running(stop.command);
  }
  if (++steps_ > 200) return AbilityStep::failed("timeout");
  if (opponent_controls(wm)) return AbilityStep::failed("ball_lost");
  const auto c = intercept_step(wm, *me, nullptr);
  if (!c) return AbilityStep::failed("unreachable");
  return AbilityStep::running(*c);
}

AbilityStep HoldBall::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr || !me->kickable) return AbilityStep::failed("not_kickable");
  if (held_ >= cycles_) return AbilityStep::done();
  ++held_;
  const protocol::ServerParams& sp = wm.params();
  const BodySim s = BodySim::of(*me);
  if (held_ == cycles_) {
    // The last cycle: a placing kick would leave the ball rolling out of
    // reach once nobody holds it; stop it where it is instead (moving with
    // the player).
    const Vec2 ball_vel = wm.ball().vel;
    const Vec2 me_vel = s.vel;
    if ((ball_vel - me_vel).norm() < 0.05) return AbilityStep::running(BodyCommand{});
    return AbilityStep::running(kick_for_accel(s, wm.ball().pos, me_vel - ball_vel, sp).command);
  }
  const Vec2 me_next = s.pos + s.vel;
  double away = me->body;
  double nearest = std::numeric_limits<double>::infinity();
  const PlayerState* nearest_opp = nullptr;
  for (const auto& p : wm.players()) {
    if (p.own_team) continue;
    const double d = (p.pos - me->pos).norm();
    if (d < nearest) {
      nearest = d;
      nearest_opp = &p;
      away = direction_of(me->pos - p.pos);
    }
  }
  double side = away;
  if (toward_ && (*toward_ - me->pos).norm() > 0.5 && nearest >= 3.0) {
    // A ball at rest beside a still player stays where it is for a cycle:
    // turn to face the next kick, whose power is largest straight ahead.
    const double face = normalize_angle(direction_of(*toward_ - me->pos) - me->body);
    const Vec2 ball_next = wm.ball().pos + wm.ball().vel;
    const bool steady = (wm.ball().vel - s.vel).norm() < 0.05 && s.vel.norm() < 0.05 &&
                        (ball_next - me_next).norm() < sp.kickable_distance() - 0.15;
    if (steady && std::fabs(face) > 10.0)
      return AbilityStep::running(protocol::TurnCmd{turn_moment_for(face, s.vel.norm(), sp)});
  }
  if (toward_ && (*toward_ - me->pos).norm() > 0.5) {
    // The next kick goes to `toward_`: a ball on that side leaves cleanly
    // in one kick; a ball behind the player needs placing kicks first.
    side = direction_of(*toward_ - me->pos);
    if (nearest_opp != nullptr && nearest < 3.0) {
      const double off = normalize_angle(direction_of(nearest_opp->pos - me->pos) - side);
      if (std::fabs(off) < 60.0) side += off > 0 ? off - 60.0 : off + 60.0;  // 60 degrees off it
    }
  }
  const Vec2 q =
      me_next + polar(0.5 * (sp.player_size + sp.ball_size + sp.kickable_distance()), side);
  const Vec2 ball = wm.ball().pos;
  return AbilityStep::running(kick_for_accel(s, ball, (q - ball) - wm.ball().vel, sp).command);
}

}  // namespace icp::agent
