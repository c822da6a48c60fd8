#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "icp/protocol/play_mode.hpp"
#include "icp/sim/world.hpp"

/// rcssserver's offside (OffsideRef of referee.cpp): at every kick, tackle or
/// touch of the ball the kicker's teammates beyond the offside line become
/// candidates; the line is the second-last opponent's x or the ball's, and
/// never inside the kicker's own half. A candidate who then touches the ball
/// (or fails a kick or tackle within offside_active_area_size of it) is
/// offside at (line, its y when the ball was played). Two kicks in one cycle
/// cancel the marks; kick-ins, corners and goal kicks set none.
namespace icp::sim {

class OffsideRule {
 public:
  explicit OffsideRule(const protocol::ServerParams& params) : params_(params) {}

  /// Player `i` kicked (accel_r: the kick's acceleration; 0 for a touch) in
  /// `mode` at `time`. Returns where the offside was when `i` is offside.
  std::optional<Eigen::Vector2d> on_ball_played(const World& world, std::size_t i,
                                                protocol::PlayMode mode, int time,
                                                double accel_r);
  /// A kick or tackle of player `i` missed the ball.
  std::optional<Eigen::Vector2d> on_failed_action(const World& world, std::size_t i) const;
  /// The play mode left play_on: the marks go.
  void clear() { candidates_.clear(); }
  /// The side whose kick counts (0 when two kicks met): the offside is theirs.
  char last_kicker_side() const { return last_kicker_side_; }
  /// The offside line of the last kick that set marks.
  double line() const { return line_; }
  bool is_candidate(std::size_t i) const;

 private:
  struct Candidate {
    std::size_t player;
    Eigen::Vector2d pos;
  };
  void mark(const World& world, std::size_t kicker);

  protocol::ServerParams params_;
  std::vector<Candidate> candidates_;
  int last_kick_time_ = -1;
  double last_kick_accel_ = 0.0;
  char last_kicker_side_ = 0;
  double line_ = 0.0;
};

}  // namespace icp::sim
