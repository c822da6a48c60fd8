#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "icp/protocol/sense_body.hpp"

/// rcssserver's `(fullstate ...)` message to a player (v13+ form) as a value.
/// Coordinates are global, as the server sends them: the left team's goal at
/// x = -52.5; angles in degrees.
namespace icp::protocol {

struct FullStatePlayer {
  char side = 'l';  ///< 'l' or 'r'
  int unum = 0;
  bool goalie = false;
  int type = 0;  ///< heterogeneous player type
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  double body = 0.0;  ///< absolute
  double neck = 0.0;  ///< relative to the body
  double stamina = 8000.0, effort = 1.0, recovery = 1.0, capacity = 130600.0;
  bool kicked = false;    ///< `k`: kicked the ball in the last cycle
  bool tackling = false;  ///< `t`: tackling
  std::optional<FocusPoint> focus_point;  ///< v18+: before the stamina
  bool operator==(const FullStatePlayer&) const = default;
};

struct FullState {
  int time = 0;
  std::string play_mode;  ///< as sent (`kick_off_l`, `goalie_catch_ball_r`, ...)
  std::string view_quality = "high";
  std::string view_width = "normal";
  /// Commands executed so far: kick dash turn catch move turn_neck change_view say.
  std::array<int, 8> counts{};
  std::optional<int> change_focus;  ///< v18+: a ninth count
  int score_own = 0;  ///< the receiver's own score comes first (v8+)
  int score_opp = 0;
  Eigen::Vector2d ball_pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d ball_vel = Eigen::Vector2d::Zero();
  std::vector<FullStatePlayer> players;
  bool operator==(const FullState&) const = default;
};

}  // namespace icp::protocol
