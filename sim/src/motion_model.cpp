#include "icp/sim/motion_model.hpp"

#include <cmath>

namespace icp::sim {

double decayed_distance(double speed, double decay, int cycles) {
  return speed * (1.0 - std::pow(decay, cycles)) / (1.0 - decay);
}

MotionState decayed_motion(const MotionState& start, double decay, int cycles) {
  const double d_k = std::pow(decay, cycles);
  return {start.pos + start.vel * ((1.0 - d_k) / (1.0 - decay)), start.vel * d_k};
}

}  // namespace icp::sim
