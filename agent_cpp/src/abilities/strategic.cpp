#include "icp/agent/abilities/strategic.hpp"

#include <cmath>

#include "icp/agent/motion.hpp"

namespace icp::agent {
namespace {

/// A turn towards the ball, or nothing when the body already points at it.
BodyCommand face_ball(const WorldModel& wm, const PlayerState& me) {
  const double angle = normalize_angle(direction_of(wm.ball().pos - me.pos) - me.body);
  if (std::fabs(angle) <= 20.0) return BodyCommand{};
  return protocol::TurnCmd{turn_moment_for(angle, me.vel.norm(), wm.params())};
}

}  // namespace

bool MoveToStratPos::may_move(const std::string& pm) {
  return pm == "before_kick_off" || pm == "goal_own" || pm == "goal_opp";
}

bool MoveToStratPos::kick_off_setup(const std::string& pm) {
  return may_move(pm) || pm == "kick_off_own" || pm == "kick_off_opp" || pm == "first_half_over";
}

Vec2 MoveToStratPos::target(const Formation& f, const WorldModel& wm) {
  return kick_off_setup(wm.playmode()) ? f.kick_off_position(wm.unum())
                                       : f.home(wm.unum(), wm.ball().pos);
}

AbilityStep MoveToStratPos::step(const WorldModel& wm) {
  if (!formation_) return AbilityStep::failed("no_formation");
  const PlayerState* me = wm.self();
  if (me == nullptr) return AbilityStep::failed("self_not_seen");
  const Vec2 t = target(*formation_, wm);
  const double d = (me->pos - t).norm();
  if (may_move(wm.playmode()))
    return AbilityStep::running(d > 0.3 ? BodyCommand{protocol::MoveCmd{t.x(), t.y()}}
                                        : face_ball(wm, *me));
  if (d > kTolerance)
    return AbilityStep::running(go_to_step(BodySim::of(*me), t, 0.5 * kTolerance, wm.params()));
  return AbilityStep::running(face_ball(wm, *me));
}

}  // namespace icp::agent
