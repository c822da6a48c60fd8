#pragma once

#include <Eigen/Core>

/// rcssserver's per-cycle motion with decay, in closed form: after k whole
/// cycles an object started at p0 with velocity v0 is at
/// p0 + v0 (1 - d^k) / (1 - d) and moves with v0 d^k.
namespace icp::sim {

struct MotionState {
  Eigen::Vector2d pos;
  Eigen::Vector2d vel;
};

/// State after `cycles` cycles of free motion with decay `decay` (0 < decay < 1).
MotionState decayed_motion(const MotionState& start, double decay, int cycles);

/// Distance covered after `cycles` cycles by an object with initial speed `speed`.
double decayed_distance(double speed, double decay, int cycles);

}  // namespace icp::sim
