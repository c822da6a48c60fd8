#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "icp/sim/game.hpp"
#include "icp/sim/rng.hpp"

/// The visual sensor: rcssserver's `(see T ...)` message (v7+ short names,
/// high quality) with its quantisation: distances
/// quantize(exp(quantize(log(d + eps), qstep)), 0.1) (qstep 0.1 for ball and
/// players, 0.01 for flags and lines), directions rounded to degrees relative
/// to the head, distance/direction changes for the ball and near players, team
/// and number dropped with the probabilities of unum_far/too_far_length and
/// team_far/too_far_length; objects behind within 3 m as (B), (P), (F), (G).
namespace icp::sim {

struct VisualParams {
  double visible_angle = 90.0;  ///< normal view width, degrees (narrow half, wide double)
  double visible_distance = 3.0;
  double quantize_step = 0.1;
  double quantize_step_l = 0.01;
  double quantize_step_dir = 0.1;  ///< of direction changes, degrees
  double unum_far_length = 20.0;
  double unum_too_far_length = 40.0;
  double team_far_length = 40.0;
  double team_too_far_length = 60.0;
};

/// A landmark of the field: its short name without parentheses and position.
struct Landmark {
  std::string name;  ///< e.g. "f c t", "g l"
  Eigen::Vector2d pos;
  bool goal = false;
};

/// rcssserver's 55 flags and 2 goals (top is negative y).
const std::vector<Landmark>& landmarks();

/// rcssserver's distance quantisation.
double quantize_distance(double dist, double qstep);

/// The see message for player `self`; `rng` decides the far-object losses.
std::string format_see(const Game& game, std::size_t self, const VisualParams& vp, Rng& rng);

}  // namespace icp::sim
