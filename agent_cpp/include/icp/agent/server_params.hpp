#pragma once

#include <string>

namespace icp::agent {

struct Sexp;

/// The soccer server parameters the basic agent's models use, with
/// rcssserver's defaults; updated from the server's `(server_param ...)`.
/// Distances in metres, speeds in metres per cycle, angles in degrees.
struct ServerParams {
  double ball_size = 0.085;
  double ball_decay = 0.94;
  double ball_speed_max = 3.0;
  double ball_accel_max = 2.7;

  double player_size = 0.3;
  double player_decay = 0.4;
  double player_speed_max = 1.05;
  double player_accel_max = 1.0;
  double inertia_moment = 5.0;

  double kickable_margin = 0.7;
  double kick_power_rate = 0.027;
  double dash_power_rate = 0.006;
  double max_power = 100.0;
  double min_power = -100.0;
  double max_moment = 180.0;
  double min_moment = -180.0;
  double stamina_max = 8000.0;

  double pitch_length = 105.0;
  double pitch_width = 68.0;
  double goal_width = 14.02;

  /// Player and ball edges at most kickable_margin apart.
  double kickable_distance() const { return player_size + ball_size + kickable_margin; }
  double half_length() const { return pitch_length / 2.0; }

  /// Takes the known `(name value)` pairs of a `(server_param ...)` message;
  /// returns how many were used.
  int apply(const Sexp& server_param);
};

}  // namespace icp::agent
