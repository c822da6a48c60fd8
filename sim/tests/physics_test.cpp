// Physics against rcssserver's closed forms and measured values.
#include <gtest/gtest.h>

#include <cmath>

#include "icp/sim/motion_model.hpp"
#include "icp/sim/player_actions.hpp"
#include "icp/sim/world.hpp"

namespace icp::sim {
namespace {

protocol::ServerParams exact() {
  protocol::ServerParams p;
  p.noise = false;
  return p;
}

PlayerState player_at(double x, double y, double body) {
  PlayerState p;
  p.pos = {x, y};
  p.body = body;
  return p;
}

class KickTravel : public ::testing::TestWithParam<double> {};

TEST_P(KickTravel, BallTravelMatchesClosedFormWithinOnePercent) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const std::size_t kicker = world.add_player(player_at(0.0, 0.0, 0.0));
  world.place_ball({0.6, 0.0});
  const double power = GetParam();
  const Eigen::Vector2d accel =
      kick_acceleration(sp, world.player(kicker), world.ball(), power, 0.0, nullptr);
  // rcssserver: eff = power * 0.027 * (1 - 0.25*0/180 - 0.25*gap/0.7), gap = 0.6 - 0.385.
  const double gap = 0.6 - sp.player_size - sp.ball_size;
  const double eff = power * 0.027 * (1.0 - 0.25 * gap / 0.7);
  ASSERT_NEAR(accel.x(), eff, 1e-12);
  const double v0 = std::min(eff, sp.ball_accel_max);
  // Cycle by cycle through Box2D against the closed form, over 50 cycles.
  world.push_ball(kicker, accel);
  for (int k = 1; k <= 50; ++k) {
    world.step();
    const double expected = decayed_distance(v0, sp.ball_decay, k);
    const double travelled = world.ball().pos.x() - 0.6;
    EXPECT_NEAR(travelled, expected, 0.01 * expected) << "power " << power << " cycle " << k;
    EXPECT_NEAR(world.ball().pos.y(), 0.0, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Powers, KickTravel, ::testing::Values(20.0, 50.0, 80.0, 100.0));

TEST(Kick, DirectionAndDistancePenalties) {
  const protocol::ServerParams sp = exact();
  PlayerState p = player_at(0.0, 0.0, 0.0);
  BallState b;
  b.pos = {0.0, 0.385};  // touching, 90 degrees to the side
  const Eigen::Vector2d a = kick_acceleration(sp, p, b, 100.0, 0.0, nullptr);
  EXPECT_NEAR(a.norm(), 100.0 * 0.027 * (1.0 - 0.25 * 90.0 / 180.0), 1e-9);
  b.pos = {1.2, 0.0};  // beyond kickable distance 1.085
  EXPECT_EQ(kick_acceleration(sp, p, b, 100.0, 0.0, nullptr).norm(), 0.0);
  b.pos = {1.0, 0.0};
  const double gap = 1.0 - 0.385;
  EXPECT_NEAR(kick_acceleration(sp, p, b, 100.0, 45.0, nullptr).norm(),
              2.7 * (1.0 - 0.25 * gap / 0.7), 1e-9);
  EXPECT_NEAR(kick_acceleration(sp, p, b, 500.0, 0.0, nullptr).norm(),
              2.7 * (1.0 - 0.25 * gap / 0.7), 1e-9);  // power clamped to 100
}

TEST(Kick, BallSpeedIsCappedAtThree) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const std::size_t k = world.add_player(player_at(0.0, 0.0, 0.0));
  world.place_ball({0.4, 0.0}, {1.5, 0.0});
  world.push_ball(k, {2.7, 0.0});
  world.step();
  // vel after the move is min(1.5 + 2.7, 3.0) * decay.
  EXPECT_NEAR(world.ball().vel.x(), 3.0 * 0.94, 1e-9);
  EXPECT_NEAR(world.ball().pos.x(), 3.4, 1e-6);
}

TEST(Dash, SteadyStateSpeedIsPointFourAtPowerHundred) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const std::size_t i = world.add_player(player_at(-30.0, 0.0, 0.0));
  std::vector<double> speeds;
  for (int k = 0; k < 30; ++k) {
    world.push_player(i, dash_acceleration(sp, world.player(i), 100.0, 0.0));
    world.step();
    speeds.push_back(world.player(i).vel.norm());
  }
  EXPECT_NEAR(speeds[0], 0.24, 1e-9);
  EXPECT_NEAR(speeds[1], 0.336, 1e-9);
  EXPECT_NEAR(speeds[2], 0.3744, 1e-9);
  EXPECT_NEAR(speeds.back(), 0.4, 1e-3);
  // Moved about 1 m a cycle once settled (speed before decay 0.4 + 0.6).
  EXPECT_NEAR(world.player(i).pos.x() - (-30.0), 29.0, 0.5);
  EXPECT_LT(world.player(i).stamina, sp.stamina_max);
}

TEST(Dash, SideAndBackRates) {
  const protocol::ServerParams sp = exact();
  PlayerState p = player_at(0.0, 0.0, 0.0);
  EXPECT_NEAR(dash_acceleration(sp, p, 100.0, 90.0).norm(), 0.6 * 0.4, 1e-9);
  EXPECT_NEAR(dash_acceleration(sp, p, 100.0, 90.0).y(), 0.6 * 0.4, 1e-9);
  EXPECT_NEAR(dash_acceleration(sp, p, 100.0, 180.0).norm(), 0.6 * 0.7, 1e-9);
  EXPECT_NEAR(dash_acceleration(sp, p, 100.0, 180.0).x(), -0.6 * 0.7, 1e-9);
  PlayerState tired = player_at(0.0, 0.0, 0.0);
  tired.effort = 0.6;
  EXPECT_NEAR(dash_acceleration(sp, tired, 100.0, 0.0).x(), 0.36, 1e-9);
  // Backward dash with negative power costs twice the power in stamina.
  PlayerState q = player_at(0.0, 0.0, 0.0);
  const Eigen::Vector2d back = dash_acceleration(sp, q, -50.0, 0.0);
  EXPECT_NEAR(back.x(), -0.3, 1e-9);
  EXPECT_NEAR(q.stamina, 8000.0 - 100.0, 1e-9);
}

TEST(Turn, MomentIsDividedByOnePlusInertiaTimesSpeed) {
  const protocol::ServerParams sp = exact();
  PlayerState p = player_at(0.0, 0.0, 0.0);
  EXPECT_NEAR(turn_angle(sp, p, 60.0, nullptr), 60.0, 1e-12);
  p.vel = {0.4, 0.0};
  EXPECT_NEAR(turn_angle(sp, p, 60.0, nullptr), 60.0 / 3.0, 1e-12);
  EXPECT_NEAR(turn_angle(sp, p, 400.0, nullptr), 180.0 / 3.0, 1e-12);
}

TEST(Stamina, RecoversByIncMaxAndEffortDropsWhenTired) {
  const protocol::ServerParams sp = exact();
  PlayerState p;
  p.stamina = 7000.0;
  update_stamina(sp, p);
  EXPECT_NEAR(p.stamina, 7045.0, 1e-9);
  EXPECT_NEAR(p.capacity, 130600.0 - 45.0, 1e-9);
  p.stamina = 2000.0;  // below 0.3 * 8000
  update_stamina(sp, p);
  EXPECT_NEAR(p.effort, 1.0 - 0.005, 1e-12);
  EXPECT_NEAR(p.recovery, 1.0 - 0.002, 1e-12);
  EXPECT_NEAR(p.stamina, 2000.0 + 45.0 * 0.998, 1e-9);
}

TEST(Catch, AreaIsAlongTheCatchDirection) {
  const protocol::ServerParams sp = exact();
  PlayerState g = player_at(0.0, 0.0, 0.0);
  BallState b;
  b.pos = {1.0, 0.3};
  EXPECT_TRUE(in_catch_area(sp, g, b, 0.0));
  EXPECT_FALSE(in_catch_area(sp, g, b, 90.0));
  b.pos = {0.0, 1.0};
  EXPECT_TRUE(in_catch_area(sp, g, b, 90.0));
  b.pos = {1.3, 0.0};
  EXPECT_FALSE(in_catch_area(sp, g, b, 0.0));
}

TEST(Collision, BallBouncesOffAPlayerInsteadOfPassingThrough) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  world.add_player(player_at(5.0, 0.0, 180.0));
  world.add_player(player_at(-20.0, 0.0, 0.0));
  world.place_ball({0.0, 0.0}, {2.0, 0.0});
  for (int k = 0; k < 10; ++k) world.step();
  EXPECT_LT(world.ball().pos.x(), 5.0);
  EXPECT_LT(world.ball().vel.x(), 0.05);
  EXPECT_EQ(world.last_toucher(), std::optional<std::size_t>(0));
}

// A ball behind-left of its kicker, kicked forward-right across the body
// (the double pass's first pass in one perturbed situation): rcssserver
// moves it to the end of its move, which is clear of the kicker.
TEST(Collision, ABallKickedAcrossItsKickersBodyPassesIt) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const std::size_t kicker = world.add_player(player_at(-16.51, 5.53, 0.0));
  world.place_ball({-16.84, 6.16});
  const Eigen::Vector2d accel =
      kick_acceleration(sp, world.player(kicker), world.ball(), 85.6, -79.1, nullptr);
  const Eigen::Vector2d start = world.ball().pos;
  world.push_ball(kicker, accel);
  world.step();
  EXPECT_NEAR((world.ball().pos - (start + accel)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((world.ball().vel - accel * sp.ball_decay).norm(), 0.0, 1e-6);
  world.step();  // and it rolls on, away from the kicker
  EXPECT_GT((world.ball().pos - world.player(kicker).pos).norm(), 2.0);
}

// A kick whose move would end inside the kicker still collides.
TEST(Collision, ABallKickedIntoItsKickerDoesNotEndInsideIt) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const std::size_t kicker = world.add_player(player_at(0.0, 0.0, 0.0));
  world.place_ball({0.8, 0.0});
  world.push_ball(kicker, {-0.8, 0.0});
  world.step();
  EXPECT_GE((world.ball().pos - world.player(kicker).pos).norm(),
            sp.player_size + sp.ball_size - 0.05);
}

TEST(Collision, ABallShotIntoTheGoalStaysInTheNet) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  world.place_ball({50.0, 1.0}, {3.0, 0.0});
  for (int k = 0; k < 20; ++k) world.step();
  EXPECT_GT(world.ball().pos.x(), 52.5 + sp.ball_size);
  EXPECT_LT(world.ball().pos.x(), 52.5 + sp.goal_depth);
}

TEST(Collision, TheBallBouncesOffAPost) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const double post_y = sp.goal_width / 2.0 + sp.goal_post_radius;
  world.place_ball({50.0, post_y}, {1.5, 0.0});
  for (int k = 0; k < 5; ++k) world.step();
  EXPECT_LT(world.ball().pos.x(), 52.5);
  EXPECT_LT(world.ball().vel.x(), 0.0);
}

TEST(Collision, PlayersDoNotOverlap) {
  const protocol::ServerParams sp = exact();
  World world(sp, 1);
  const std::size_t a = world.add_player(player_at(0.0, 0.0, 0.0));
  const std::size_t b = world.add_player(player_at(3.0, 0.0, 180.0));
  for (int k = 0; k < 10; ++k) {
    world.push_player(a, dash_acceleration(sp, world.player(a), 100.0, 0.0));
    world.push_player(b, dash_acceleration(sp, world.player(b), 100.0, 0.0));
    world.step();
    // Box2D's soft contacts allow a few centimetres of overlap, never passing.
    EXPECT_GE((world.player(a).pos - world.player(b).pos).norm(), 2 * sp.player_size - 0.05);
    EXPECT_LT(world.player(a).pos.x(), world.player(b).pos.x());
  }
}

TEST(Noise, SameSeedSameMotionOtherSeedOtherMotion) {
  protocol::ServerParams sp;
  auto run = [&](std::uint64_t seed) {
    World w(sp, seed);
    const std::size_t k = w.add_player(player_at(0.0, 0.0, 0.0));
    w.place_ball({0.5, 0.0});
    w.push_ball(k, kick_acceleration(sp, w.player(k), w.ball(), 100.0, 0.0, &w.rng()));
    for (int i = 0; i < 20; ++i) w.step();
    return w.ball().pos;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  // Noisy travel stays near the noiseless one.
  EXPECT_NEAR(run(7).norm(), decayed_distance(2.7 * (1 - 0.25 * 0.115 / 0.7), 0.94, 20), 3.0);
}

}  // namespace
}  // namespace icp::sim
