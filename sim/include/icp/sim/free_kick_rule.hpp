#pragma once

#include <optional>

#include "icp/protocol/play_mode.hpp"
#include "icp/sim/world.hpp"

/// rcssserver's free-kick rule (FreeKickRef of referee.cpp): the kick that
/// takes a restart starts play; the restart's kicker may kick again (a
/// compound kick) but, once it has dashed, touching the ball again before
/// any other player is a free_kick_fault (free_kick_faults). At a goal kick
/// an opponent touching the ball gives the goal kick again.
namespace icp::sim {

class FreeKickRule {
 public:
  enum class Verdict { None, PlayOn, GoalKickAgain, Fault };

  /// Player `i` kicked or tackled the ball in `mode`.
  Verdict on_kick(const World& world, std::size_t i, protocol::PlayMode mode);
  /// Player `i` ran into the ball in `mode`.
  Verdict on_touch(const World& world, std::size_t i, protocol::PlayMode mode);
  /// The play mode changed to `mode`.
  void on_mode_change(protocol::PlayMode mode) {
    if (mode != protocol::PlayMode::PlayOn) taken_ = false;
  }
  /// Whether the restart's kick was taken and its kicker not yet released.
  bool kick_taken() const { return taken_; }
  std::optional<std::size_t> taker() const {
    return taken_ ? std::optional<std::size_t>(taker_) : std::nullopt;
  }

 private:
  bool again(const World& world, std::size_t i) const;
  void take(const World& world, std::size_t i);

  bool taken_ = false;
  std::size_t taker_ = 0;
  int taker_dashes_ = 0;
};

}  // namespace icp::sim
