#pragma once

#include <string_view>
#include <vector>

/// rcssserver 19's parameter lists: every name its server_param and
/// player_param messages carry, in their order (sorted by name: rcssserver
/// keeps them in a std::map), its default value as printed, and the client
/// version from which it is sent.
namespace icp::protocol {

struct RcssParamDefault {
  std::string_view name;
  std::string_view value;  ///< as rcssserver prints it (strings quoted)
  int version = 0;         ///< sent to clients of this version and later
};

const std::vector<RcssParamDefault>& rcssserver_server_params();
const std::vector<RcssParamDefault>& rcssserver_player_params();

}  // namespace icp::protocol
