#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "icp/protocol/player_command.hpp"
#include "icp/protocol/trainer_command.hpp"

/// Parser of client commands. It never throws: bad input gives rcssserver's
/// error word (`illegal_command_form`, `unknown_command`, ...) and a
/// human-readable detail.
namespace icp::protocol {

template <typename Command>
struct ParsedMessage {
  std::vector<Command> commands;  ///< every well-formed command, in order
  std::string error;              ///< rcssserver error word of the first bad one, or empty
  std::string detail;             ///< what was wrong, for logs
  bool ok() const { return error.empty(); }
};

/// Parses one UDP datagram from a player: one or more commands.
ParsedMessage<PlayerCommand> parse_player_message(std::string_view text);

/// Parses one UDP datagram from a trainer.
ParsedMessage<TrainerCommand> parse_trainer_message(std::string_view text);

}  // namespace icp::protocol
