#pragma once

#include <string>

#include "icp/protocol/server_params.hpp"

/// The parameter messages a server sends a player after its init.
namespace icp::protocol {

/// `(server_param (name value)...)`: rcssserver 19's parameters that a client
/// of `version` gets, in rcssserver's order and by its names, with the values
/// in force for those this server has and rcssserver's defaults for the rest.
std::string format_server_param(const ServerParams& params, bool sync_mode,
                                double version = 19.0);

/// `(player_param (name value)...)`: rcssserver 19's list.
std::string format_player_param(const PlayerParams& params);

/// `(player_type (id 0) ...)` for the default type built from `params`, with
/// the fields rcssserver sends a client of `version`.
std::string format_player_type(const ServerParams& params, double version = 19.0);

}  // namespace icp::protocol
