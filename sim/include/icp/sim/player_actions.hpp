#pragma once

#include <Eigen/Core>

#include "icp/protocol/angle.hpp"
#include "icp/protocol/server_params.hpp"
#include "icp/sim/player_state.hpp"
#include "icp/sim/rng.hpp"

/// rcssserver's formulas for the body commands, as pure functions of the
/// state. Angles in degrees, accelerations in metres per cycle squared.
namespace icp::sim {

/// Normalises an angle to (-180, 180] (the protocol's convention).
using protocol::normalize_angle;

/// Effective kick acceleration on the ball: power clamped to
/// [min_power, max_power], times kick_power_rate, reduced by
/// 0.25·dir_diff/180° and 0.25·gap/kickable_margin (gap between the edges of
/// player and ball), plus kick noise of up to kick_rand · eff · |power| /
/// max_power + kick_rand · |ball vel| when `rng` is given.
/// Zero when the ball is not kickable.
Eigen::Vector2d kick_acceleration(const protocol::ServerParams& sp, const PlayerState& player,
                                  const BallState& ball, double power, double dir, Rng* rng);

/// Dash: consumes stamina from `player` and returns the acceleration
/// effort · power · dir_rate · dash_power_rate along body + dir (backwards for
/// negative power), with dir_rate 1 forward, side_dash_rate at ±90°,
/// back_dash_rate at 180°.
Eigen::Vector2d dash_acceleration(const protocol::ServerParams& sp, PlayerState& player,
                                  double power, double dir);

/// Turn: the body angle change moment · (1 + noise) / (1 + inertia_moment · speed).
double turn_angle(const protocol::ServerParams& sp, const PlayerState& player, double moment,
                  Rng* rng);

/// Once per cycle: recovery and effort decay/increase, stamina recovery
/// limited by the stamina capacity.
void update_stamina(const protocol::ServerParams& sp, PlayerState& player);

/// Tackle (rcssserver v12+): the probability that it fails, from the ball's
/// position in the body frame: (x / tackle_dist)^6 + (y / tackle_width)^6
/// (tackle_back_dist behind); >= 1 means out of reach.
double tackle_fail_probability(const protocol::ServerParams& sp, const PlayerState& player,
                               const BallState& ball);

/// The acceleration of a successful tackle towards body + `angle`:
/// (max_back + (max - max_back)(1 - |angle|/180)) · tackle_power_rate ·
/// (1 - 0.5 |ball direction in the body frame| / 180), plus noise when `rng`.
Eigen::Vector2d tackle_acceleration(const protocol::ServerParams& sp, const PlayerState& player,
                                    const BallState& ball, double angle, double fail_prob,
                                    Rng* rng);

/// True when the ball centre is within the kickable distance of the player.
bool is_kickable(const protocol::ServerParams& sp, const PlayerState& player,
                 const BallState& ball);

/// True when the ball lies in the catchable rectangle (catchable_area_l long
/// along body + dir, catchable_area_w wide).
bool in_catch_area(const protocol::ServerParams& sp, const PlayerState& player,
                   const BallState& ball, double dir);

}  // namespace icp::sim
