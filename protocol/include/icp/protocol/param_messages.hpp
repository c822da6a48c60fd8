#pragma once

#include <string>

#include "icp/protocol/server_params.hpp"

/// The parameter messages a server sends a player after its init.
namespace icp::protocol {

/// `(server_param (name value)...)` with the values in force, followed by
/// constants rcssserver announces that this server does not vary.
std::string format_server_param(const ServerParams& params, bool sync_mode);

/// `(player_param (name value)...)`.
std::string format_player_param(const PlayerParams& params);

/// `(player_type (id 0) ...)` for the default type built from `params`.
std::string format_player_type(const ServerParams& params);

}  // namespace icp::protocol
