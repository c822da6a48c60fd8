#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

/// rcssserver's answer to the trainer's (look): `(ok look TIME ((g l) X Y)
/// ((g r) X Y) ((b) X Y VX VY) ((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK)
/// ...)` as a value, in global coordinates. The same objects are rcssserver's
/// `(see_global TIME ...)`, sent every cycle to a trainer with `(eye on)`.
namespace icp::protocol {

struct LookPlayer {
  std::string team;  ///< as sent ("null" for a team without a name)
  int unum = 0;
  bool goalie = false;
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  double body = 0.0;  ///< absolute, degrees
  double neck = 0.0;  ///< relative to the body, degrees
  bool operator==(const LookPlayer&) const = default;
};

struct LookReply {
  bool see_global = false;  ///< `(see_global T ...)` rather than `(ok look T ...)`
  int time = 0;
  Eigen::Vector2d goal_l{-52.5, 0.0};
  Eigen::Vector2d goal_r{52.5, 0.0};
  Eigen::Vector2d ball_pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d ball_vel = Eigen::Vector2d::Zero();
  std::vector<LookPlayer> players;
  bool operator==(const LookReply&) const = default;
};

}  // namespace icp::protocol
