#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "icp/protocol/play_mode.hpp"
#include "icp/sim/back_pass_rule.hpp"
#include "icp/sim/free_kick_rule.hpp"
#include "icp/sim/offside_rule.hpp"
#include "icp/sim/rng.hpp"
#include "icp/sim/world.hpp"

/// The referee, after rcssserver's (referee.cpp): play modes, goals, the ball
/// out over touch and goal lines, restarts with the ball placed where
/// rcssserver places it, opponents kept kick_off_clear_distance from the
/// ball, offside, back passes, the goalie's catch outside its area, free-kick
/// faults, fouls from tackles with yellow and red cards, halves and the score.
/// An infringement stops play for rcssserver's 30 cycles (offside_l,
/// foul_charge_l, ...), then the other side has its free kick. It acts on the
/// events of a cycle (kicks, tackles, catches, touches) and on the world after
/// each cycle's motion.
namespace icp::sim {

/// A change of play mode, as announced by `(hear T referee MSG)`.
struct RefereeCall {
  int time = 0;
  protocol::PlayMode mode = protocol::PlayMode::PlayOn;
  std::string message;  ///< the mode name, goal_l_N, goalie_catch_ball_l, yellow_card_l_5, ...
};

class Referee {
 public:
  /// rcssserver waits this long after an infringement before the free kick,
  /// and clears the offenders from the ball for its last kClearCycles.
  static constexpr int kPauseCycles = 30;
  static constexpr int kClearCycles = 5;

  /// `seed` seeds the referee's own draws (whether a foul is seen).
  explicit Referee(const protocol::ServerParams& params,
                   protocol::PlayMode start = protocol::PlayMode::BeforeKickOff,
                   std::uint64_t seed = 1);

  protocol::PlayMode mode() const { return mode_; }
  const std::array<int, 2>& score() const { return score_; }  ///< {left, right}
  /// Player index of the goalie holding the ball after a catch, if any.
  std::optional<std::size_t> ball_catcher() const { return catcher_; }
  const OffsideRule& offside() const { return offside_; }

  /// Changes the mode now (trainer, kick-off, scenario start); sets up the
  /// restart: places the ball for kick-offs and clears opponents.
  void change_mode(World& world, protocol::PlayMode mode, int time);

  /// Whether player `i` may kick in the current mode (rcssserver forbids
  /// kicks in before_kick_off, goal_*, time_over and the infringements' pauses;
  /// at restarts only the side that has the restart kicks).
  bool may_kick(const World& world, std::size_t i) const;
  /// Whether `move` works for player `i` now (before kick-off, after a goal,
  /// or the goalie holding the ball, up to goalie_max_moves).
  bool may_move(const World& world, std::size_t i) const;

  /// Player `i` kicked the ball this cycle with acceleration `accel_r`
  /// (ends a restart; offside, free-kick fault, back pass bookkeeping).
  void on_kick(World& world, std::size_t i, int time, double accel_r);
  /// Player `i` tackled the ball away; `intentional`: `(tackle DIR on)` with
  /// an opponent on the ball. `dashed[j]`: player j dashed this cycle.
  void on_tackle(World& world, std::size_t i, int time, double accel_r, bool intentional,
                 const std::vector<bool>& dashed);
  /// A kick or tackle of player `i` missed the ball (offside near the ball).
  void on_failed_kick(World& world, std::size_t i, int time);
  /// Goalie `i` caught the ball (anywhere: outside its area it is a catch
  /// fault, after a teammate's kick a back pass).
  void on_catch(World& world, std::size_t i, int time);
  /// The ball ran into the players of world.touched() during this cycle's
  /// motion (call after World::step, with the time of the cycle's commands).
  void on_touches(World& world, int time);

  /// Judges the state after a cycle's motion at game time `time`.
  void judge(World& world, int time);

  /// The calls made since the last take_calls().
  std::vector<RefereeCall> take_calls();

 private:
  void call(protocol::PlayMode mode, int time, std::string message = {});
  void restart_at(World& world, protocol::PlayMode mode, const Eigen::Vector2d& pos, int time,
                  std::string message = {});
  void clear_opponents(World& world);
  void clear_players_from_ball(World& world, char side);
  void keep_offside_players_back(World& world);
  void reset_for_kick_off(World& world);
  void check_ball(World& world, int time);
  bool check_goal(World& world, int time, const Eigen::Vector2d& prev);
  void after_pause(World& world, int time);
  void call_offside(World& world, Eigen::Vector2d at, int time);
  void call_free_kick_fault(World& world, std::size_t kicker, int time);
  void call_catch_fault(World& world, char side, int time);
  void call_foul(World& world, std::size_t tackler, int time);
  void send_off(World& world, std::size_t i, int time);
  void apply(World& world, FreeKickRule::Verdict v, std::size_t i, int time);
  void ball_played(World& world, std::size_t i, int time, double accel_r, bool touch);
  bool in_penalty_area(char side, const Eigen::Vector2d& p) const;

  protocol::ServerParams params_;
  protocol::PlayMode mode_;
  int mode_since_ = 0;
  std::array<int, 2> score_{0, 0};
  std::optional<std::size_t> catcher_;
  bool goal_kick_taken_ = false;  ///< goal kick kicked, ball not yet out of the area
  Eigen::Vector2d prev_ball_{0.0, 0.0};
  bool have_prev_ball_ = false;
  std::vector<RefereeCall> calls_;
  OffsideRule offside_;
  FreeKickRule free_kick_;
  BackPassRule back_pass_;
  Rng rng_;
  int pause_cycles_ = 0;          ///< cycles since the infringement
  Eigen::Vector2d offside_at_{0.0, 0.0};
  bool indirect_ = false;         ///< an indirect free kick is being played: no goal
  std::optional<std::size_t> indirect_kicker_;
};

}  // namespace icp::sim
