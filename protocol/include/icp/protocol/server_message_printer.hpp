#pragma once

#include <string>

#include "icp/protocol/server_message.hpp"

namespace icp::protocol {

/// Prints a message as rcssserver sends it (numbers with 6 significant
/// digits); parse_server_message gives it back.
std::string format_server_message(const ServerMessage& message);

}  // namespace icp::protocol
