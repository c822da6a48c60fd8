#pragma once

#include <optional>

#include "icp/protocol/play_mode.hpp"
#include "icp/protocol/player_command.hpp"
#include "icp/sim/scenario.hpp"
#include "icp/sim/world.hpp"

/// Built-in scripted players. Each cycle a bot reads the true state and
/// returns at most one body command, as a client would send it.
namespace icp::sim {

/// The command of bot `self` (a player index of `world`) with behaviour `spec`.
std::optional<protocol::PlayerCommand> bot_command(const BotSpec& spec, const World& world,
                                                   std::size_t self, protocol::PlayMode mode,
                                                   bool may_kick);

/// Turn-or-dash towards `target`; nullopt when within `tolerance` metres.
std::optional<protocol::PlayerCommand> go_to_point(const protocol::ServerParams& sp,
                                                   const PlayerState& p,
                                                   const Eigen::Vector2d& target, double tolerance);

/// The kick that changes the ball's velocity to `desired` (m/cycle), as far
/// as the kick power allows; nullopt when the ball is not kickable.
std::optional<protocol::KickCmd> kick_for_velocity(const protocol::ServerParams& sp,
                                                   const PlayerState& p, const BallState& ball,
                                                   const Eigen::Vector2d& desired);

/// The point where player `p` can first reach the ball moving freely, with
/// the number of cycles it takes (rcssserver's decay model, 1 m/cycle).
std::pair<Eigen::Vector2d, int> interception_point(const protocol::ServerParams& sp,
                                                   const PlayerState& p, const BallState& ball);

}  // namespace icp::sim
