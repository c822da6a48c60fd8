#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

/// Angles as the protocol gives them: degrees, normalised to (-180, 180].
namespace icp::protocol {

inline double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }
inline double rad2deg(double rad) { return rad * 180.0 / std::numbers::pi; }

/// Normalises to (-180, 180]; 0 for a non-finite angle.
inline double normalize_angle(double deg) {
  if (!std::isfinite(deg)) return 0.0;
  double a = std::fmod(deg, 360.0);
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

/// The vector of length `length` in direction `deg`.
inline Eigen::Vector2d polar(double length, double deg) {
  return {length * std::cos(deg2rad(deg)), length * std::sin(deg2rad(deg))};
}

}  // namespace icp::protocol
