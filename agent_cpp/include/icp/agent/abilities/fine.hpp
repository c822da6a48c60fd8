#pragma once

#include "icp/agent/ability.hpp"

/// Fine abilities: one server command, done in the cycle they are sent. Their
/// arguments are bounded to the server's ranges first (as rcssserver would
/// bound them), since our server refuses a command outside them.
namespace icp::agent {

/// kick(power, dir): dir relative to the body. Fails `not_kickable`.
class Kick : public Ability {
 public:
  Kick(double power, double dir) : power_(power), dir_(dir) {}
  const char* name() const override { return "kick"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  double power_, dir_;
};

/// dash(power).
class Dash : public Ability {
 public:
  explicit Dash(double power) : power_(power) {}
  const char* name() const override { return "dash"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  double power_;
};

/// turn(moment): the raw turn command (the actual turn shrinks with speed).
class Turn : public Ability {
 public:
  explicit Turn(double moment) : moment_(moment) {}
  const char* name() const override { return "turn"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  double moment_;
};

/// move(x, y): teleport, own frame; the server only obeys it before kick-off and after goals.
class Move : public Ability {
 public:
  Move(double x, double y) : x_(x), y_(y) {}
  const char* name() const override { return "move"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  double x_, y_;
};

}  // namespace icp::agent
