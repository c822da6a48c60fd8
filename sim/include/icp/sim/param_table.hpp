#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "icp/sim/server_params.hpp"

/// The parameters by name: what `(server_param ...)`/`(player_param ...)` and
/// the game log header print, and what a scenario's "params" may override.
namespace icp::sim {

struct ParamEntry {
  std::string_view name;  ///< rcssserver's name where it has one
  std::variant<double ServerParams::*, int ServerParams::*, bool ServerParams::*> member;
  bool announced = true;  ///< printed in (server_param ...); false: this server's own
};

const std::vector<ParamEntry>& server_param_table();

/// Sets parameter `name`; false when there is no such parameter.
bool set_server_param(ServerParams& params, std::string_view name, double value);

/// `(server_param (name value)...)` with the values in force, followed by
/// constants rcssserver announces that this server does not vary.
std::string format_server_param(const ServerParams& params, bool sync_mode);

/// `(player_param (name value)...)`.
std::string format_player_param(const PlayerParams& params);

/// `(player_type (id 0) ...)` for the default type built from `params`.
std::string format_player_type(const ServerParams& params);

}  // namespace icp::sim
