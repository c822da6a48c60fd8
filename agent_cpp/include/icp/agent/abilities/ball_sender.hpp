#pragma once

#include "icp/agent/ability.hpp"

namespace icp::agent {

/// The kick planner behind kickTo, directPass, goalShot and dribble: sends
/// the ball so that it passes `target` with `end_speed` (m/cycle). When one
/// kick cannot give the ball that velocity it first places the ball around
/// the player (still kickable, not touching) where a second kick can, at
/// most kMaxKicks kicks in all; the last one is the best it can do.
class BallSender {
 public:
  static constexpr int kMaxKicks = 3;

  /// Done (with the final kick) when the ball is on its way; running with a
  /// placing kick; failed `not_kickable` if the ball is not kickable before
  /// the first kick (after a kick, losing it means it left: done).
  AbilityStep step(const WorldModel& wm, const Vec2& target, double end_speed);
  int kicks() const { return kicks_; }

 private:
  int kicks_ = 0;
};

/// kickTo(p, endSpeed): the ball passes p with endSpeed (0: comes to rest at p).
class KickTo : public Ability {
 public:
  KickTo(Vec2 p, double end_speed) : p_(p), end_speed_(end_speed) {}
  const char* name() const override { return "kickTo"; }
  AbilityStep step(const WorldModel& wm) override { return sender_.step(wm, p_, end_speed_); }

 private:
  Vec2 p_;
  double end_speed_;
  BallSender sender_;
};

/// directPass(receiver, mode): to teammate `receiver` (where it will stand
/// still), arriving with 0.6 (slow), 1.0 (normal) or 1.6 (fast) m/cycle
/// (the paper's pass_SLOW, pass_NORMAL, pass_FAST are accepted too).
/// Fails `unknown_receiver` if the teammate is not in the world model.
class DirectPass : public Ability {
 public:
  DirectPass(int receiver, double end_speed) : receiver_(receiver), end_speed_(end_speed) {}
  const char* name() const override { return "directPass"; }
  AbilityStep step(const WorldModel& wm) override;
  /// The end speed of a mode name, or a negative number if it is unknown.
  static double end_speed_of(const std::string& mode);

 private:
  int receiver_;
  double end_speed_;
  BallSender sender_;
};

/// goalShot: at full speed to the point of the opponents' goal line that
/// leaves the opponents (the goalie) the least chance to reach the ball.
class GoalShot : public Ability {
 public:
  const char* name() const override { return "goalShot"; }
  AbilityStep step(const WorldModel& wm) override;
  /// The chosen point for the current world.
  static Vec2 best_target(const WorldModel& wm);

 private:
  bool chosen_ = false;
  Vec2 target_ = Vec2::Zero();
  BallSender sender_;
};

}  // namespace icp::agent
