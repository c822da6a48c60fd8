#pragma once

#include <optional>
#include <string>

#include "icp/protocol/player_command.hpp"

namespace icp::agent {

/// One primitive server command (at most one of kick/dash/turn/move a cycle).
struct BodyCommand {
  enum Kind { kNone, kKick, kDash, kTurn, kMove };
  Kind kind = kNone;
  double a = 0;  ///< kick/dash power, turn moment, move x
  double b = 0;  ///< kick direction, move y

  static BodyCommand none() { return {}; }
  static BodyCommand kick(double power, double dir) { return {kKick, power, dir}; }
  static BodyCommand dash(double power) { return {kDash, power, 0}; }
  static BodyCommand turn(double moment) { return {kTurn, moment, 0}; }
  static BodyCommand move(double x, double y) { return {kMove, x, y}; }

  /// The player command, none for kNone.
  std::optional<protocol::PlayerCommand> to_command() const;
  /// The command as the protocol library prints it, "" for kNone.
  std::string to_protocol() const;
};

}  // namespace icp::agent
