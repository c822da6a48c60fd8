#pragma once

#include <string>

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

  /// The protocol text, "" for kNone.
  std::string to_protocol() const;
};

}  // namespace icp::agent
