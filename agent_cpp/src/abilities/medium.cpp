#include "icp/agent/abilities/medium.hpp"

#include "icp/agent/motion.hpp"

namespace icp::agent {

AbilityStep TurnToPoint::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  const Vec2 from = wm.player_pos_in(*me, 1);
  const double angle = normalize_angle(direction_of(p_ - from) - me->body);
  return AbilityStep::done(protocol::TurnCmd{turn_moment_for(angle, me->vel.norm(), wm.params())});
}

AbilityStep DashToPoint::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  return AbilityStep::done(go_to_step(BodySim::of(*me), p_, 0.2, wm.params()));
}

AbilityStep KickToPoint::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr || !me->kickable) return AbilityStep::failed("not_kickable");
  const Vec2 ball = wm.ball().pos;
  const Vec2 wanted = polar(speed_, direction_of(p_ - ball));
  const KickPlan plan = kick_for_accel(BodySim::of(*me), ball, wanted - wm.ball().vel, wm.params());
  return AbilityStep::done(plan.command);
}

}  // namespace icp::agent
