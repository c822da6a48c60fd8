#pragma once

#include <Eigen/Core>
#include <cmath>

#include "icp/protocol/angle.hpp"

/// Plane geometry in the own team's frame: metres, degrees (counter-clockwise
/// from +x; rcssserver's y axis points down the screen, which does not
/// change any formula here).
namespace icp::agent {

using Vec2 = Eigen::Vector2d;

// The protocol's angle convention and helpers.
using protocol::deg2rad;
using protocol::normalize_angle;
using protocol::polar;
using protocol::rad2deg;

/// Direction of `v` in degrees (0 for the zero vector).
inline double direction_of(const Vec2& v) {
  return v.squaredNorm() == 0.0 ? 0.0 : rad2deg(std::atan2(v.y(), v.x()));
}

}  // namespace icp::agent
