#include "icp/sim/back_pass_rule.hpp"

namespace icp::sim {

void BackPassRule::touched_by(char side) {
  (side == 'l' ? touched_l_ : touched_r_) = true;
  if (touched_l_ && touched_r_) clear();
}

void BackPassRule::on_kick(const World& world, std::size_t i, int time) {
  touched_by(world.player(i).side);
  if (touched_l_ && touched_r_) return;
  if (last_ != i) before_last_ = last_;
  last_ = i;
  last_time_ = time;
}

void BackPassRule::on_touch(const World& world, std::size_t i) { touched_by(world.player(i).side); }

std::optional<std::size_t> BackPassRule::on_catch(const World& world, std::size_t goalie,
                                                  int time) const {
  if (!world.params().back_passes || !last_) return std::nullopt;
  const char side = world.player(goalie).side;
  if (world.player(*last_).side != side) return std::nullopt;
  const bool before_opponent = before_last_ && world.player(*before_last_).side != side;
  // The goalie's own kick after an opponent's is no back pass.
  if (*last_ == goalie && before_opponent) return std::nullopt;
  // Nor a kick in the cycle of the catch (the goalie caught it as it was played).
  if (time == last_time_ && (!before_last_ || before_opponent)) return std::nullopt;
  return last_;
}

}  // namespace icp::sim
