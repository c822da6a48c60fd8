#pragma once

#include <optional>

#include "icp/agent/abilities/ball_sender.hpp"
#include "icp/agent/ability.hpp"

/// Coarse abilities that move the player (several cycles each).
namespace icp::agent {

/// intercept: runs (turn, then dash) to the earliest point where the
/// rolling ball can be reached, recomputed each cycle from the ball's
/// decaying path. Done when the ball is kickable; fails `unreachable`
/// (nothing within 100 cycles) or `timeout` (150 cycles).
class Intercept : public Ability {
 public:
  static constexpr int kHorizon = 100;
  const char* name() const override { return "intercept"; }
  AbilityStep step(const WorldModel& wm) override;
  /// Server cycle at which the first step predicted the ball kickable (-1 before).
  int predicted_cycle() const { return predicted_cycle_; }

 private:
  int predicted_cycle_ = -1;
  int steps_ = 0;
};

/// moveToPos(p, tolerance): go-to policy until within `tolerance` metres of
/// p (done); fails `timeout` after 300 cycles.
class MoveToPos : public Ability {
 public:
  MoveToPos(Vec2 p, double tolerance) : p_(p), tolerance_(tolerance) {}
  const char* name() const override { return "moveToPos"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  Vec2 p_;
  double tolerance_;
  int steps_ = 0;
};

/// dribble(target): small kicks towards target (about 6 m ahead each), then
/// intercepting the ball again. Done when the ball is kickable within 1.5 m
/// of target; fails `ball_lost` (an opponent controls it), `timeout` (400).
class Dribble : public Ability {
 public:
  explicit Dribble(Vec2 target) : target_(target) {}
  const char* name() const override { return "dribble"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  Vec2 target_;
  BallSender touch_;
  bool kicking_ = false;
  int steps_ = 0;
};

/// receivePass: goes to where the moving ball can be reached, then stops it
/// with one kick. Done when the ball is kickable and slower than 0.15 m/cycle;
/// fails `unreachable`, `ball_lost` or `timeout` (200 cycles).
class ReceivePass : public Ability {
 public:
  const char* name() const override { return "receivePass"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  int steps_ = 0;
};

/// holdBall(cycles = 1[, toward]): keeps the ball kickable for `cycles`
/// cycles, placed on the side away from the nearest opponent or, given the
/// point of the next kick, on that side (where one kick can send it there)
/// unless an opponent within 3 m is within 60 degrees of it. Fails
/// `not_kickable`.
class HoldBall : public Ability {
 public:
  explicit HoldBall(int cycles, std::optional<Vec2> toward = std::nullopt)
      : cycles_(cycles), toward_(toward) {}
  const char* name() const override { return "holdBall"; }
  AbilityStep step(const WorldModel& wm) override;

 private:
  int cycles_;
  std::optional<Vec2> toward_;
  int held_ = 0;
};

/// stop: ends at once; sent to preempt the running ability.
class Stop : public Ability {
 public:
  const char* name() const override { return "stop"; }
  AbilityStep step(const WorldModel&) override { return AbilityStep::done(); }
};

}  // namespace icp::agent
