#pragma once

#include <memory>
#include <string>

#include "icp/agent/abilities/strategic.hpp"
#include "icp/agent/ability.hpp"
#include "icp/agent/body_command.hpp"
#include "icp/agent/formation.hpp"

namespace icp::agent {

/// What a body with a formation and no controller plays by itself
/// (`icp_agent --formation FILE`, docs/AGENT.md): a goalie catches a ball
/// it may catch (should_catch); with the ball at its feet a player kicks
/// (choose_kick); the teammate expected first at the ball (chaser)
/// intercepts it; everyone else runs moveToStratPos. In the opponents'
/// restarts nobody goes for the ball.
class FormationPlay {
 public:
  enum class Choice { kPosition, kIntercept, kKick, kCatch };
  explicit FormationPlay(std::shared_ptr<const Formation> formation)
      : position_(std::move(formation)) {}

  /// The command for this cycle.
  BodyCommand step(const WorldModel& wm);
  Choice last_choice() const { return last_; }

  /// play_on, or a restart of our own: the ball is ours to play.
  static bool ours_to_play(const std::string& playmode);
  /// The teammate (unum) that reaches the ball first by a straight-line
  /// estimate at top speed (ties to the lower unum; the last kicker is left
  /// out while the ball it kicked still rolls, the goalie unless the ball is
  /// in its penalty area). The same for every teammate that sees the same
  /// world, so exactly one of them goes.
  static int chaser(const WorldModel& wm);
  /// Self is the goalie, in play_on, the ball within its catchable reach
  /// and in its own penalty area, the last kick not a teammate's (the back
  /// pass rule), and its last catch at least catch_ban_cycle cycles ago.
  static bool should_catch(const WorldModel& wm, int last_catch_cycle);
  /// The kick for the ball at self's feet: goalShot within 25 m of the
  /// opponents' goal; else a directPass to the most advanced teammate 8 to
  /// 30 m away with no opponent within 4 m of it or 2 m of the ball's path;
  /// else a clearance 25 m towards the opponents' goal.
  static std::unique_ptr<Ability> choose_kick(const WorldModel& wm);

 private:
  MoveToStratPos position_;
  std::unique_ptr<Ability> kick_;  ///< a kick of several cycles under way
  bool kick_takes_restart_ = false;  ///< kick_ began outside play_on
  /// Cycle of our kick that took a restart: no second touch before another
  /// player's (the referee's free-kick fault); -1 when not held back.
  int restart_kick_cycle_ = -1;
  int last_catch_cycle_ = -1000;
  Choice last_ = Choice::kPosition;
};

}  // namespace icp::agent
