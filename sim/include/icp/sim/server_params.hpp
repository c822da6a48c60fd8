#pragma once

/// The rcssserver parameters the physics and referee use, with rcssserver's
/// defaults. Distances in metres, speeds in metres per cycle, angles in degrees.
namespace icp::sim {

struct ServerParams {
  double ball_size = 0.085;
  double ball_decay = 0.94;
  double ball_rand = 0.05;
  double ball_speed_max = 3.0;
  double ball_accel_max = 2.7;

  double player_size = 0.3;
  double player_decay = 0.4;
  double player_rand = 0.1;
  double player_speed_max = 1.05;
  double player_accel_max = 1.0;
  double inertia_moment = 5.0;

  double kickable_margin = 0.7;
  double kick_power_rate = 0.027;
  double kick_rand = 0.1;
  double dash_power_rate = 0.006;
  double stamina_max = 8000.0;
  double stamina_inc_max = 45.0;
  double effort_min = 0.6;

  double pitch_length = 105.0;
  double pitch_width = 68.0;
  double goal_width = 14.02;
  double goal_depth = 2.44;

  int half_time_cycles = 3000;
};

}  // namespace icp::sim
