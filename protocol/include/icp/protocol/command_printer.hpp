#pragma once

#include <string>

#include "icp/protocol/player_command.hpp"
#include "icp/protocol/trainer_command.hpp"

/// Printer of client commands, in the form a client sends them. Numbers are
/// printed exactly, so that parse(format_command(c)) == c.
namespace icp::protocol {

std::string format_command(const PlayerCommand& command);
std::string format_command(const TrainerCommand& command);

}  // namespace icp::protocol
