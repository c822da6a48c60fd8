#pragma once

#include <optional>
#include <string>
#include <variant>

#include "icp/sim/play_mode.hpp"

/// The commands clients send, as values. Player commands follow the
/// rcssserver player protocol (version 15+); trainer commands the offline
/// coach protocol. Angles in degrees, powers as in rcssserver (-100..100).
namespace icp::sim {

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
/// A well-formed rcssserver command this server accepts without effect
/// (attentionto, pointto, ear, synch_see, compression, clang, ...).
struct IgnoredCmd {
  std::string name;
  bool operator==(const IgnoredCmd&) const = default;
};

using PlayerCommand =
    std::variant<InitCmd, ReconnectCmd, ByeCmd, DashCmd, TurnCmd, KickCmd, MoveCmd, CatchCmd,
                 TurnNeckCmd, TackleCmd, SayCmd, DoneCmd, ChangeViewCmd, IgnoredCmd>;

// Trainer (offline coach) commands.
struct TrainerInitCmd {
  double version = 3.0;
  bool operator==(const TrainerInitCmd&) const = default;
};
struct TrainerMoveBallCmd {
  double x = 0.0, y = 0.0;
  std::optional<double> vx, vy;
  bool operator==(const TrainerMoveBallCmd&) const = default;
};
struct TrainerMovePlayerCmd {
  std::string team;
  int unum = 0;
  double x = 0.0, y = 0.0;  ///< global coordinates
  std::optional<double> body;
  std::optional<double> vx, vy;
  bool operator==(const TrainerMovePlayerCmd&) const = default;
};
struct TrainerChangeModeCmd {
  PlayMode mode = PlayMode::PlayOn;
  bool operator==(const TrainerChangeModeCmd&) const = default;
};
struct TrainerStartCmd {
  bool operator==(const TrainerStartCmd&) const = default;
};
struct TrainerLookCmd {
  bool operator==(const TrainerLookCmd&) const = default;
};
struct TrainerRecoverCmd {
  bool operator==(const TrainerRecoverCmd&) const = default;
};
struct TrainerDoneCmd {
  bool operator==(const TrainerDoneCmd&) const = default;
};
struct TrainerByeCmd {
  bool operator==(const TrainerByeCmd&) const = default;
};
struct TrainerEarCmd {
  bool on = true;
  bool operator==(const TrainerEarCmd&) const = default;
};
struct TrainerEyeCmd {
  bool on = true;
  bool operator==(const TrainerEyeCmd&) const = default;
};

using TrainerCommand =
    std::variant<TrainerInitCmd, TrainerMoveBallCmd, TrainerMovePlayerCmd, TrainerChangeModeCmd,
                 TrainerStartCmd, TrainerLookCmd, TrainerRecoverCmd, TrainerDoneCmd, TrainerByeCmd,
                 TrainerEarCmd, TrainerEyeCmd>;

}  // namespace icp::sim
