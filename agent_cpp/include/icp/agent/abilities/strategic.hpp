#pragma once

#include <memory>
#include <string>

#include "icp/agent/ability.hpp"
#include "icp/agent/formation.hpp"

/// Positioning by the team's formation (persistent abilities: they run until
/// a new command replaces them).
namespace icp::agent {

/// moveToStratPos: keeps the player at its formation home position for the
/// current ball position in play, and at its kick-off position before a
/// kick-off, at a kick-off, after a goal and at half time (by `move` where
/// the server obeys it: before_kick_off and goal_*; running elsewhere).
/// Within kTolerance of the target it turns to the ball. Never ends by
/// itself; fails `no_formation` when the body has none.
class MoveToStratPos : public Ability {
 public:
  static constexpr double kTolerance = 1.0;
  explicit MoveToStratPos(std::shared_ptr<const Formation> formation)
      : formation_(std::move(formation)) {}
  const char* name() const override { return "moveToStratPos"; }
  AbilityStep step(const WorldModel& wm) override;

  /// Where `f` puts this player (wm.unum()) in this world.
  static Vec2 target(const Formation& f, const WorldModel& wm);
  /// The play modes in which players stand at their kick-off positions.
  static bool kick_off_setup(const std::string& playmode);
  /// The play modes in which the server obeys (move).
  static bool may_move(const std::string& playmode);

 private:
  std::shared_ptr<const Formation> formation_;
};

}  // namespace icp::agent
