#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "icp/protocol/server_message.hpp"

namespace icp::protocol {

/// Parses one datagram from the server; nullopt with `error` set when it is
/// not an S-expression or a known message is malformed.
std::optional<ServerMessage> parse_server_message(std::string_view text,
                                                  std::string* error = nullptr);

}  // namespace icp::protocol
