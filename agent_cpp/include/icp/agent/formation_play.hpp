#pragma once

#include <memory>
#include <string>

#include "icp/agent/abilities/strategic.hpp"
#include "icp/agent/ability.hpp"
#include "icp/agent/body_command.hpp"
#include "icp/agent/formation.hpp"

namespace icp::agent {

/// What a body with a formation and no controller plays by itself
/// (`icp_agent --formation FILE`, docs/AGENT.md): with the ball at its feet
/// it kicks (choose_kick); the teammate expected first at the ball
/// (chaser) intercepts it; everyone else runs moveToStratPos. In the
/// opponents' restarts nobody goes for the ball.
class FormationPlay {
 public:
  enum class Choice { kPosition, kIntercept, kKick };
  explicit FormationPlay(std::shared_ptr<const Formation> formation)
      : position_(std::move(formation)) {}

  /// The command for this cycle.
  BodyCommand step(const WorldModel& wm);
  Choice last_choice() const { return last_; }

  /// play_on, or a restart of our own: the ball is ours to play.
  static bool ours_to_play(const std::string& playmode);
  /// The teammate (unum) that reaches the ball first by a straight-line
  /// estimate at top speed (ties to the lower unum; the last kicker is left
  /// out while the ball it kicked still rolls). The same for every teammate
  /// that sees the same world, so exactly one of them goes.
  static int chaser(const WorldModel& wm);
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
  Choice last_ = Choice::kPosition;
};

}  // namespace icp::agent
