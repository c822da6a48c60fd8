#pragma once

#include <Eigen/Core>

#include "icp/protocol/server_params.hpp"

/// rcssserver's referee geometry (referee.cpp: truncateToPitch,
/// moveOutOfPenalty, moveOutOfGoalArea, inPenaltyArea), so restarts put the
/// ball where rcssserver puts it. `side` names whose area: 'l', 'r', or 0 for
/// both.
namespace icp::sim::field {

/// The point clamped onto the pitch (the lines included).
Eigen::Vector2d truncate_to_pitch(const protocol::ServerParams& sp, Eigen::Vector2d pos);

/// A point inside the side's penalty area moved just outside its front corner
/// on the same half (y > 0: the lower corner): a free kick against a team is
/// never taken in its penalty area.
Eigen::Vector2d move_out_of_penalty(const protocol::ServerParams& sp, char side,
                                    Eigen::Vector2d pos);

/// A point inside the side's goal area moved just in front of its line.
Eigen::Vector2d move_out_of_goal_area(const protocol::ServerParams& sp, char side,
                                      Eigen::Vector2d pos);

/// Whether the ball at `pos` is at least partly in the side's penalty area
/// (FIFA: the area grown by the ball's radius), as rcssserver judges catches.
bool in_penalty_area(const protocol::ServerParams& sp, char side, const Eigen::Vector2d& pos);

}  // namespace icp::sim::field
