#include "icp/sim/motion_model.hpp"

#include <gtest/gtest.h>

#include "icp/protocol/server_params.hpp"

namespace icp::sim {
namespace {

TEST(MotionModel, ClosedFormMatchesStepping) {
  const protocol::ServerParams params;
  MotionState stepped{{1.0, -2.0}, {2.5, 0.5}};
  const MotionState start = stepped;
  for (int k = 1; k <= 40; ++k) {
    stepped.pos += stepped.vel;
    stepped.vel *= params.ball_decay;
    const MotionState closed = decayed_motion(start, params.ball_decay, k);
    EXPECT_NEAR((closed.pos - stepped.pos).norm(), 0.0, 1e-9) << "cycle " << k;
    EXPECT_NEAR((closed.vel - stepped.vel).norm(), 0.0, 1e-9) << "cycle " << k;
  }
}

TEST(MotionModel, BallAtMaxSpeedTravelsFiftyMetresInTheLimit) {
  EXPECT_NEAR(decayed_distance(3.0, 0.94, 10000), 50.0, 1e-9);
  EXPECT_NEAR(decayed_distance(3.0, 0.94, 1), 3.0, 1e-12);
}

}  // namespace
}  // namespace icp::sim
