#pragma once

#include <optional>

#include "icp/agent/body_command.hpp"
#include "icp/agent/geometry.hpp"
#include "icp/agent/world_model.hpp"
#include "icp/protocol/server_params.hpp"

/// The server's motion model, used to predict and to plan: one cycle is
/// `vel += accel` (clamped), `pos += vel`, `vel *= decay`.
namespace icp::agent {

/// A player's kinematic state for simulation.
struct BodySim {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double body = 0;  ///< degrees
  double effort = 1;
  static BodySim of(const PlayerState& p) { return {p.pos, p.vel, p.body, p.effort}; }
};

/// Advances `s` by one cycle under `command` (dash, turn or none).
void simulate(BodySim& s, const BodyCommand& command, const protocol::ServerParams& sp);

/// Turn moment that turns the body by `angle` degrees at speed `speed`
/// (clamped to the server's moment range).
double turn_moment_for(double angle, double speed, const protocol::ServerParams& sp);

/// Kick power rate (ball acceleration per unit power) for `ball` relative to
/// player `p`: kick_power_rate * (1 - 0.25 dir_diff/180 - 0.25 edge_dist/kickable_margin).
double kick_rate(const BodySim& p, const Vec2& ball, const protocol::ServerParams& sp);

/// The kick giving the ball acceleration `accel` (or as much of it as
/// max power allows, in its direction). `exact` tells which.
struct KickPlan {
  BodyCommand command;
  bool exact = false;
};
KickPlan kick_for_accel(const BodySim& p, const Vec2& ball, const Vec2& accel,
                        const protocol::ServerParams& sp);

/// Speed a ball needs now to pass `distance` metres on with speed `end_speed`.
double first_speed_for(double distance, double end_speed, const protocol::ServerParams& sp);

/// The go-to policy shared by prediction and execution: turn towards
/// `target` if the body points too far off, otherwise dash (less than full
/// power when that would overshoot); nothing within `stop_radius`.
BodyCommand go_to_step(const BodySim& s, const Vec2& target, double stop_radius,
                       const protocol::ServerParams& sp);

/// Earliest cycle k (0 = now) at which player `p`, running the go-to policy
/// towards the ball's position at k, has the ball within `radius`; the
/// ball rolls undisturbed. std::nullopt beyond `horizon` cycles.
struct Interception {
  int cycles = 0;
  Vec2 point = Vec2::Zero();  ///< ball position at that cycle
};
std::optional<Interception> predict_interception(const WorldModel& wm, const PlayerState& p,
                                                 double radius, int horizon);

}  // namespace icp::agent
