#pragma once

#include <string_view>
#include <variant>
#include <vector>

#include "icp/protocol/server_params.hpp"
#include "icp/protocol/sexp.hpp"

/// The server parameters by name: what `(server_param ...)` announces, what
/// a receiver takes from it, and what a scenario's "params" may override.
namespace icp::protocol {

struct ParamEntry {
  std::string_view name;  ///< rcssserver's name where it has one
  std::variant<double ServerParams::*, int ServerParams::*, bool ServerParams::*> member;
  bool announced = true;  ///< printed in (server_param ...); false: this server's own
};

const std::vector<ParamEntry>& server_param_table();

/// Sets parameter `name`; false when there is no such parameter.
bool set_server_param(ServerParams& params, std::string_view name, double value);

/// Takes the announced `(name value)` pairs of a `(server_param ...)`
/// message whose value is a number; returns how many were taken.
int apply_server_param(ServerParams& params, const SExp& server_param);

}  // namespace icp::protocol
