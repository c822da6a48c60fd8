#pragma once

#include "icp/agent/ability.hpp"

/// Medium abilities: one command computed from a goal, done when sent.
namespace icp::agent {

/// turnToPoint(p): turns the body towards p as far as one turn can.
class TurnToPoint : public Ability {
 public:
  explicit TurnToPoint(Vec2 p) : p_(p) {}
  const char* name() const override { return "turnToPoint"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  Vec2 p_;
};

/// dashToPoint(p): one step of the go-to policy (turn if off course, else a
/// dash that does not overshoot p).
class DashToPoint : public Ability {
 public:
  explicit DashToPoint(Vec2 p) : p_(p) {}
  const char* name() const override { return "dashToPoint"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  Vec2 p_;
};

/// kickToPoint(p, speed): one kick sending the ball towards p with `speed`
/// (m/cycle), or as fast as one kick allows. Fails `not_kickable`.
class KickToPoint : public Ability {
 public:
  KickToPoint(Vec2 p, double speed) : p_(p), speed_(speed) {}
  const char* name() const override { return "kickToPoint"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  Vec2 p_;
  double speed_;
};

}  // namespace icp::agent
