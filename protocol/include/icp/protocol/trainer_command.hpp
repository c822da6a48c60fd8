#pragma once

#include <optional>
#include <string>
#include <variant>

#include "icp/protocol/play_mode.hpp"

/// The commands a trainer (offline coach) sends, as values. Global
/// coordinates, angles in degrees.
namespace icp::protocol {

struct TrainerInitCmd {
  double version = 3.0;
  bool operator==(const TrainerInitCmd&) const = default;
};
/// rcssserver's `(move (ball) X Y [DIR [VX VY]])`: DIR is read and ignored
/// (a ball has no direction), as rcssserver does.
struct TrainerMoveBallCmd {
  double x = 0.0, y = 0.0;
  std::optional<double> dir;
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

}  // namespace icp::protocol
