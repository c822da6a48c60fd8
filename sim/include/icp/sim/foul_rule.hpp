#pragma once

#include <vector>

#include "icp/sim/rng.hpp"
#include "icp/sim/world.hpp"

/// rcssserver's fouls from tackles (Referee::checkFoul of referee.cpp). For
/// every opponent of the tackler who can kick the ball: an intentional foul
/// (`(tackle DIR on)`) charges it (frozen foul_cycles) and is seen with
/// foul_detect_probability; otherwise, an opponent who dashed this cycle,
/// is nearer than the ball, in front of the tackler within both bodies'
/// width and facing within 90 degrees of the ball makes the tackle a foul
/// seen with foul_detect_probability. A seen intentional foul on such an
/// opponent is a yellow card (red with red_card_probability); a seen
/// unintentional one is a yellow card with red_card_probability
/// (rcssserver's rule, which draws the red card's probability for it).
namespace icp::sim {

struct FoulVerdict {
  bool charge = false;  ///< the referee calls foul_charge
  bool yellow = false;
  bool red = false;
  std::vector<std::size_t> charged;  ///< opponents an intentional foul froze
};

/// A draw with probability `p`: from `rng` when `noise` is on, else true
/// exactly when p >= 1/2 (a run with noise off is the same for every seed).
bool draw(Rng& rng, bool noise, double p);

/// `dashed[j]`: player j dashed in this cycle.
FoulVerdict judge_tackle(const World& world, std::size_t tackler, bool intentional,
                         const std::vector<bool>& dashed, Rng& rng);

}  // namespace icp::sim
