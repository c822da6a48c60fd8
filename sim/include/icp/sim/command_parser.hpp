#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "icp/sim/command.hpp"

/// Parser and printer of client commands. The parser never throws: bad input
/// gives rcssserver's error word (`illegal_command_form`, `unknown_command`)
/// and a human-readable detail.
namespace icp::sim {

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

/// Prints a command in the form a client sends it; parse(format(c)) == c.
std::string format_command(const PlayerCommand& command);
std::string format_command(const TrainerCommand& command);

/// Formats a number as rcssserver's streams do (6 significant digits).
std::string format_number(double value);

}  // namespace icp::sim
