#include "icp/sim/field_areas.hpp"

#include <algorithm>
#include <cmath>

namespace icp::sim::field {
namespace {

constexpr double kEps = 1.0e-10;  // rcssserver's EPS

bool covers(char side, char which) { return side == 0 || side == which; }

}  // namespace

Eigen::Vector2d truncate_to_pitch(const protocol::ServerParams& sp, Eigen::Vector2d pos) {
  pos.x() = std::clamp(pos.x(), -sp.half_length(), sp.half_length());
  pos.y() = std::clamp(pos.y(), -sp.half_width(), sp.half_width());
  return pos;
}

Eigen::Vector2d move_out_of_penalty(const protocol::ServerParams& sp, char side,
                                    Eigen::Vector2d pos) {
  const double front = sp.half_length() - sp.penalty_area_length;
  const double edge_y = sp.penalty_area_width / 2.0 + kEps;
  const bool in_y = std::fabs(pos.y()) <= sp.penalty_area_width / 2.0;
  if (covers(side, 'l') && pos.x() <= -front && in_y) {
    pos = {-front + kEps, pos.y() > 0.0 ? edge_y : -edge_y};
  }
  if (covers(side, 'r') && pos.x() >= front && std::fabs(pos.y()) <= sp.penalty_area_width / 2.0) {
    pos = {front - kEps, pos.y() > 0.0 ? edge_y : -edge_y};
  }
  return pos;
}

Eigen::Vector2d move_out_of_goal_area(const protocol::ServerParams& sp, char side,
                                      Eigen::Vector2d pos) {
  const double front = sp.half_length() - sp.goal_area_length;
  const bool in_y = std::fabs(pos.y()) <= sp.goal_area_width / 2.0;
  if (covers(side, 'l') && pos.x() <= -front && in_y) pos.x() = -front + kEps;
  if (covers(side, 'r') && pos.x() >= front && in_y) pos.x() = front - kEps;
  return pos;
}

bool in_penalty_area(const protocol::ServerParams& sp, char side, const Eigen::Vector2d& pos) {
  const double r = sp.ball_size;
  const bool in_y = std::fabs(pos.y()) <= sp.penalty_area_width / 2.0 + r;
  const double hl = sp.half_length();
  const double len = sp.penalty_area_length;
  // rcssserver's RArea is centred on the area and grown by the ball on every side.
  if (covers(side, 'l') && in_y && pos.x() >= -hl - r && pos.x() <= -hl + len + r) return true;
  if (covers(side, 'r') && in_y && pos.x() <= hl + r && pos.x() >= hl - len - r) return true;
  return false;
}

}  // namespace icp::sim::field
