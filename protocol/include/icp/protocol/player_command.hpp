#pragma once

#include <string>
#include <vector>
#include <variant>

/// The commands a player sends, as values (rcssserver player protocol,
/// version 15+). Angles in degrees, powers as in rcssserver (-100..100).
/// Whoever handles commands visits PlayerCommand with one overload per
/// alternative, so a command added here does not compile until it is handled.
namespace icp::protocol {

struct InitCmd {
  std::string team;
  double version = 3.0;
  bool goalie = false;
  bool operator==(const InitCmd&) const = default;
};
struct ReconnectCmd {
  std::string team;
  int unum = 0;
  bool operator==(const ReconnectCmd&) const = default;
};
struct ByeCmd {
  bool operator==(const ByeCmd&) const = default;
};
struct DashCmd {
  double power = 0.0;
  double dir = 0.0;  ///< relative to the body, degrees
  bool operator==(const DashCmd&) const = default;
};
struct TurnCmd {
  double moment = 0.0;
  bool operator==(const TurnCmd&) const = default;
};
struct KickCmd {
  double power = 0.0;
  double dir = 0.0;
  bool operator==(const KickCmd&) const = default;
};
struct MoveCmd {
  double x = 0.0;  ///< own-side coordinates: the own goal is at x = -52.5
  double y = 0.0;
  bool operator==(const MoveCmd&) const = default;
};
struct CatchCmd {
  double dir = 0.0;
  bool operator==(const CatchCmd&) const = default;
};
struct TurnNeckCmd {
  double moment = 0.0;
  bool operator==(const TurnNeckCmd&) const = default;
};
struct TackleCmd {
  double power_or_angle = 0.0;  ///< v12+: the direction, degrees relative to the body
  bool foul = false;
  bool operator==(const TackleCmd&) const = default;
};
struct SayCmd {
  std::string message;
  bool operator==(const SayCmd&) const = default;
};
struct DoneCmd {
  bool operator==(const DoneCmd&) const = default;
};
struct ChangeViewCmd {
  std::string width;    ///< narrow, normal, wide
  std::string quality;  ///< high, low or empty
  bool operator==(const ChangeViewCmd&) const = default;
};
/// (sense_body): the server answers with a sense_body message at once.
/// rcssserver 18's `(change_focus DIST DIR)`: moves the focus point by DIST
/// metres and DIR degrees.
struct ChangeFocusCmd {
  double dist = 0.0, dir = 0.0;
  bool operator==(const ChangeFocusCmd&) const = default;
};
struct SenseBodyCmd {
  bool operator==(const SenseBodyCmd&) const = default;
};
/// (score): the server answers with the score.
struct ScoreCmd {
  bool operator==(const ScoreCmd&) const = default;
};
/// A well-formed rcssserver command this server accepts without effect
/// (attentionto, pointto, ear, synch_see, compression, clang, ...).
struct IgnoredCmd {
  std::string name;
  std::vector<std::string> args;  ///< the arguments as written (clang's `(ver 7 8)`)
  bool operator==(const IgnoredCmd&) const = default;
};

using PlayerCommand = std::variant<InitCmd, ReconnectCmd, ByeCmd, DashCmd, TurnCmd, KickCmd,
                                   MoveCmd, CatchCmd, TurnNeckCmd, TackleCmd, SayCmd, DoneCmd,
                                   ChangeViewCmd, ChangeFocusCmd, SenseBodyCmd, ScoreCmd,
                                   IgnoredCmd>;

}  // namespace icp::protocol
