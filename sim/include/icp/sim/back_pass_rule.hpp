#pragma once

#include <optional>

#include "icp/sim/world.hpp"

/// rcssserver's back pass (CatchRef of referee.cpp): the last two players who
/// kicked the ball are remembered; a goalie catching a ball its own team
/// kicked last is a back pass, unless the goalie kicked it last after an
/// opponent, or the kick and the catch came in the same cycle. A cycle in
/// which both teams touched the ball forgets the kickers.
namespace icp::sim {

class BackPassRule {
 public:
  void on_kick(const World& world, std::size_t i, int time);
  void on_touch(const World& world, std::size_t i);
  /// The goalie `goalie` caught the ball at `time`: the back passer, if the
  /// catch was a back pass.
  std::optional<std::size_t> on_catch(const World& world, std::size_t goalie, int time) const;
  /// Play stopped: the kickers are forgotten.
  void clear() { last_.reset(), before_last_.reset(); }
  /// The referee's cycle ended: the teams' touches of the cycle are forgotten.
  void end_cycle() { touched_l_ = touched_r_ = false; }

 private:
  void touched_by(char side);

  std::optional<std::size_t> last_;
  std::optional<std::size_t> before_last_;
  int last_time_ = -1;
  bool touched_l_ = false;
  bool touched_r_ = false;
};

}  // namespace icp::sim
