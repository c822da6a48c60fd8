#include "icp/sim/free_kick_rule.hpp"

namespace icp::sim {
namespace {

bool is_goal_kick(protocol::PlayMode m) {
  return m == protocol::PlayMode::GoalKickL || m == protocol::PlayMode::GoalKickR;
}

}  // namespace

bool FreeKickRule::again(const World& world, std::size_t i) const {
  return taken_ && taker_ == i && world.params().free_kick_faults &&
         world.player(i).counts.dash > taker_dashes_;
}

void FreeKickRule::take(const World& world, std::size_t i) {
  taken_ = true;
  taker_ = i;
  taker_dashes_ = world.player(i).counts.dash;
}

FreeKickRule::Verdict FreeKickRule::on_kick(const World& world, std::size_t i,
                                            protocol::PlayMode mode) {
  using protocol::PlayMode;
  if (is_goal_kick(mode)) {
    if (world.player(i).side != protocol::play_mode_side(mode)) {
      taken_ = false;
      return Verdict::GoalKickAgain;
    }
    const bool fault = again(world, i);
    take(world, i);
    return fault ? Verdict::Fault : Verdict::None;
  }
  if (protocol::offence_side(mode) != 0) return Verdict::None;
  if (mode != PlayMode::PlayOn) {
    take(world, i);
    return Verdict::PlayOn;
  }
  if (!taken_) return Verdict::None;
  if (taker_ == i && world.params().free_kick_faults) {
    return again(world, i) ? Verdict::Fault : Verdict::None;
  }
  taken_ = false;
  return Verdict::None;
}

FreeKickRule::Verdict FreeKickRule::on_touch(const World& world, std::size_t i,
                                             protocol::PlayMode mode) {
  if (is_goal_kick(mode) && world.player(i).side != protocol::play_mode_side(mode)) {
    taken_ = false;
    return Verdict::GoalKickAgain;
  }
  if (!taken_) return Verdict::None;
  if (taker_ == i && world.params().free_kick_faults) {
    // A touch without a dash since the kick is the ball rolling into its kicker.
    return again(world, i) ? Verdict::Fault : Verdict::None;
  }
  taken_ = false;
  return Verdict::None;
}

}  // namespace icp::sim
