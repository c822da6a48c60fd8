#pragma once

#include <string>

/// The rcssserver parameters, with rcssserver's defaults (server.conf of
/// rcssserver 19): the server's physics and referee run on them, it announces
/// them in `(server_param ...)` and `(player_param ...)`, and the agent's
/// models take them from there. Distances in metres, speeds in metres per
/// cycle, angles in degrees, time in cycles unless named `_ms`.
namespace icp::protocol {

struct ServerParams {
  // ball
  double ball_size = 0.085;
  double ball_decay = 0.94;
  double ball_rand = 0.05;
  double ball_speed_max = 3.0;
  double ball_accel_max = 2.7;
  double ball_weight = 0.2;

  // players (the default player type 0)
  double player_size = 0.3;
  double player_decay = 0.4;
  double player_rand = 0.1;
  double player_speed_max = 1.05;
  double player_accel_max = 1.0;
  double player_weight = 60.0;
  double inertia_moment = 5.0;

  // kick
  double kickable_margin = 0.7;
  double kick_power_rate = 0.027;
  double kick_rand = 0.1;
  double max_power = 100.0;
  double min_power = -100.0;
  double max_moment = 180.0;
  double min_moment = -180.0;
  double max_neck_moment = 180.0;
  double min_neck_moment = -180.0;
  double max_neck_ang = 90.0;
  double min_neck_ang = -90.0;

  // dash and stamina
  double dash_power_rate = 0.006;
  double side_dash_rate = 0.4;
  double back_dash_rate = 0.7;
  double max_dash_power = 100.0;
  double min_dash_power = -100.0;  ///< rcssserver 19: 0 (a back dash is DIR 180 there)
  double max_dash_angle = 180.0;
  double min_dash_angle = -180.0;
  double dash_angle_step = 1.0;
  double stamina_max = 8000.0;
  double stamina_inc_max = 45.0;
  double stamina_capacity = 130600.0;
  double extra_stamina = 50.0;
  double recover_dec_thr = 0.3;
  double recover_dec = 0.002;
  double recover_min = 0.5;
  double effort_dec_thr = 0.3;
  double effort_dec = 0.005;
  double effort_inc_thr = 0.6;
  double effort_inc = 0.01;
  double effort_min = 0.6;
  double effort_max = 1.0;

  // tackle
  double tackle_dist = 2.0;       ///< reach in front of the body
  double tackle_back_dist = 0.0;  ///< reach behind
  double tackle_width = 1.25;
  double tackle_exponent = 6.0;
  int tackle_cycles = 10;  ///< the tackler cannot act for this long
  double tackle_power_rate = 0.027;
  double max_tackle_power = 100.0;
  double max_back_tackle_power = 0.0;
  double tackle_rand_factor = 2.0;
  double foul_exponent = 10.0;         ///< tackle_exponent of a foul tackle (tackle ... on)
  int foul_cycles = 5;                 ///< a fouled player is frozen this long
  double foul_detect_probability = 0.5;  ///< the referee sees a foul with this probability
  double red_card_probability = 0.0;   ///< a seen foul is a red (intentional) or yellow card

  // goalie
  double catchable_area_l = 1.2;
  double catchable_area_w = 1.0;
  double catch_probability = 1.0;
  int catch_ban_cycle = 5;
  int goalie_max_moves = 2;
  bool back_passes = true;  ///< a goalie catching a teammate's kick is a back pass

  // field
  double pitch_length = 105.0;
  double pitch_width = 68.0;
  double pitch_margin = 5.0;
  double goal_width = 14.02;
  double goal_depth = 2.44;
  double goal_post_radius = 0.06;
  double penalty_area_length = 16.5;
  double penalty_area_width = 40.32;
  double goal_area_length = 5.5;
  double goal_area_width = 18.32;
  double corner_kick_margin = 1.0;
  double kick_off_clear_distance = 9.15;
  double center_circle_r = 9.15;

  // referee and time
  int half_time_cycles = 3000;
  int nr_normal_halfs = 2;
  int simulator_step_ms = 100;
  int synch_offset_ms = 60;
  int synch_timeout_ms = 1250;  ///< sync mode: wait this long for (done) at most
  int drop_ball_time = 100;     ///< cycles a restart may last before a drop ball
  bool use_offside = true;
  double offside_active_area_size = 2.5;  ///< a failed kick this near the ball is offside
  double offside_kick_margin = 9.15;      ///< offside players are kept this far behind the line
  bool free_kick_faults = true;  ///< a restart's kicker dribbling on is a free_kick_fault
  int after_goal_cycles = 50;   ///< cycles in goal_l/goal_r before the kick-off
  double say_msg_size = 10.0;
  double audio_cut_dist = 50.0;

  // noise switch (not an rcssserver parameter): off makes every run exact
  bool noise = true;

  // Box2D integration (not rcssserver): sub-steps per cycle. At least 2 so
  // that no step moves the ball more than Box2D's 2 m limit; 4 so that two
  // players meeting head-on (2 m/cycle closing speed) cannot pass through.
  int physics_steps_per_cycle = 4;

  double half_length() const { return pitch_length / 2.0; }
  double half_width() const { return pitch_width / 2.0; }
  /// Distance between centres at which a player can kick the ball.
  double kickable_distance() const { return player_size + ball_size + kickable_margin; }
};

/// rcssserver's player_param: the player parameters this server fixes; the heterogeneous players'
/// deltas (which do not apply with one player type) are sent at rcssserver
/// 19's defaults (param_messages.cpp).
struct PlayerParams {
  int player_types = 1;  ///< only the default type (SIM.md, "Not covered")
  int subs_max = 3;
  int pt_max = 1;
  int random_seed = -1;
  int allow_mult_default_type = 0;
};

}  // namespace icp::protocol
