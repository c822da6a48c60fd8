#pragma once

#include <optional>
#include <string>
#include <vector>

#include "icp/agent/blackboard/layout.hpp"
#include "icp/agent/geometry.hpp"
#include "icp/protocol/full_state.hpp"
#include "icp/protocol/server_params.hpp"

namespace icp::agent {

/// A player: unum > 0 for a teammate (or self), -unum for an opponent, 0 none.
using PlayerId = int;

struct BallState {
  Vec2 pos = Vec2::Zero();  ///< metres, own frame
  Vec2 vel = Vec2::Zero();  ///< metres per cycle (after this cycle's decay)
  bool valid = false;
};

struct PlayerState {
  int unum = 0;
  bool own_team = false;
  bool goalie = false;
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double body = 0;  ///< degrees, own frame
  double neck = 0;  ///< degrees relative to the body
  double stamina = 8000, effort = 1;
  bool kicked = false;    ///< kicked the ball in the last cycle
  bool kickable = false;  ///< the ball is within kickable distance
  PlayerId id() const { return own_team ? unum : -unum; }
};

/// Something the world model noticed between two cycles.
struct WorldEvent {
  enum Kind { kPlaymode, kBallKicked, kPassReceived };
  Kind kind = kPlaymode;
  std::string playmode;  ///< kPlaymode: the new (own/opp) play mode
  PlayerId player = 0;   ///< kBallKicked: kicker; kPassReceived: receiver
};

/// Maps rcssserver's sided play modes to the own point of view:
/// `kick_off_l` -> `kick_off_own` for the left team, `goal_r_2` -> `goal_opp`.
std::string own_playmode(const std::string& server_name, char side);

/// The world as the basic agent sees it, in the own team's frame (own goal
/// at x = -half_length, opponents' at +half_length), from full-state messages.
class WorldModel {
 public:
  explicit WorldModel(protocol::ServerParams params = {});

  void set_identity(char side, int unum);
  void set_params(const protocol::ServerParams& params) { params_ = params; }
  /// 1 (default) uses full state as is; below 1 blends the ball's observed
  /// position and velocity with the prediction (for a noisy full state).
  void set_ball_filter(double alpha) { filter_alpha_ = alpha; }

  /// Takes the full state of a new cycle and returns what changed.
  std::vector<WorldEvent> update(const protocol::FullState& fs);

  const protocol::ServerParams& params() const { return params_; }
  int cycle() const { return cycle_; }
  char side() const { return side_; }
  int unum() const { return unum_; }
  const std::string& playmode() const { return playmode_; }
  int score_own() const { return score_own_; }
  int score_opp() const { return score_opp_; }
  const BallState& ball() const { return ball_; }
  const std::vector<PlayerState>& players() const { return players_; }
  const PlayerState* self() const;
  const PlayerState* find(PlayerId id) const;
  /// The closest player with the ball kickable, if any.
  const PlayerState* ball_owner() const;
  PlayerId last_kicker() const { return last_kicker_; }
  bool self_kickable() const { return self() != nullptr && self()->kickable; }

  /// Ball position and velocity after `k` more cycles without kicks.
  Vec2 ball_pos_in(int k) const;
  Vec2 ball_vel_in(int k) const;
  /// A player's position after `k` cycles without commands.
  Vec2 player_pos_in(const PlayerState& p, int k) const;

  /// The blackboard image of this world.
  bb::WorldSnapshot snapshot() const;

 private:
  bool is_kickable(const PlayerState& p, const Vec2& ball) const;
  Vec2 to_own(const Vec2& v) const { return side_ == 'r' ? Vec2(-v) : v; }
  double to_own_dir(double deg) const { return side_ == 'r' ? normalize_angle(deg + 180.0) : deg; }

  protocol::ServerParams params_;
  char side_ = 'l';
  int unum_ = 0;
  int cycle_ = -1;
  std::string playmode_;
  int score_own_ = 0, score_opp_ = 0;
  BallState ball_;
  std::vector<PlayerState> players_;
  PlayerId last_kicker_ = 0;
  PlayerId pass_from_ = 0;  ///< teammate whose kick has not been received yet
  double filter_alpha_ = 1.0;
};

}  // namespace icp::agent
