#pragma once

#include <optional>
#include <string>

#include "icp/protocol/player_command.hpp"
#include "icp/protocol/server_params.hpp"
#include "icp/protocol/trainer_command.hpp"

/// The ranges of the commands' arguments: rcssserver's parameters (powers,
/// moments, dash angles) and the field with its margin. rcssserver clamps a
/// power or angle outside its range and pulls a player moved off the field
/// back into it; this server refuses such a command instead (the server
/// answers `(error illegal_command_form)`), so that a huge but finite number
/// (`(move 1e308 -1)`) never reaches the physics, and the client learns that
/// its command was not carried out.
namespace icp::protocol {

/// What is out of range in `command` ("move: x 1e+308 outside -57.5..57.5"),
/// or nullopt when every argument is within its range.
std::optional<std::string> out_of_range(const PlayerCommand& command, const ServerParams& params);

/// The same for a trainer's command: positions within the field and its
/// margin, velocities at most the ball's or the player's top speed, a body
/// direction within the moment range.
std::optional<std::string> out_of_range(const TrainerCommand& command, const ServerParams& params);

}  // namespace icp::protocol
