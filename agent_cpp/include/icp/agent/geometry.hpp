#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

/// Plane geometry in the own team's frame: metres, degrees (counter-clockwise
/// from +x; rcssserver's y axis points down the screen, which does not
/// change any formula here).
namespace icp::agent {

using Vec2 = Eigen::Vector2d;

inline double deg2rad(double d) { return d * std::numbers::pi / 180.0; }
inline double rad2deg(double r) { return r * 180.0 / std::numbers::pi; }

/// Normalises to (-180, 180].
inline double normalize_angle(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180.0) deg -= 360.0;
  if (deg <= -180.0) deg += 360.0;
  return deg;
}

/// Direction of `v` in degrees (0 for the zero vector).
inline double direction_of(const Vec2& v) {
  return v.squaredNorm() == 0.0 ? 0.0 : rad2deg(std::atan2(v.y(), v.x()));
}

/// The vector of length `len` in direction `deg`.
inline Vec2 polar(double len, double deg) {
  return {len * std::cos(deg2rad(deg)), len * std::sin(deg2rad(deg))};
}

}  // namespace icp::agent
