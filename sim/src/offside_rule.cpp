#include "icp/sim/offside_rule.hpp"

#include <algorithm>

namespace icp::sim {

bool OffsideRule::is_candidate(std::size_t i) const {
  return std::any_of(candidates_.begin(), candidates_.end(),
                     [i](const Candidate& c) { return c.player == i; });
}

std::optional<Eigen::Vector2d> OffsideRule::on_ball_played(const World& world, std::size_t i,
                                                           protocol::PlayMode mode, int time,
                                                           double accel_r) {
  if (!params_.use_offside) return std::nullopt;
  if (last_kick_time_ == time) {
    // Two players played the ball in one cycle: nobody's pass counts.
    last_kicker_side_ = 0;
    candidates_.clear();
    return std::nullopt;
  }
  last_kick_accel_ = 0.0;
  last_kick_time_ = time;
  if (last_kick_accel_ < accel_r) {
    last_kicker_side_ = world.player(i).side;
    last_kick_accel_ = accel_r;
  }
  for (const Candidate& c : candidates_) {
    if (c.player == i) {
      const Eigen::Vector2d at = c.pos;
      candidates_.clear();
      return at;
    }
  }
  candidates_.clear();
  using protocol::PlayMode;
  // No offside from a goal kick, a kick-in or a corner kick.
  if (mode == PlayMode::GoalKickL || mode == PlayMode::GoalKickR || mode == PlayMode::KickInL ||
      mode == PlayMode::KickInR || mode == PlayMode::CornerKickL || mode == PlayMode::CornerKickR) {
    return std::nullopt;
  }
  mark(world, i);
  return std::nullopt;
}

void OffsideRule::mark(const World& world, std::size_t kicker) {
  const PlayerState& k = world.player(kicker);
  // In the kicker's attacking direction (+x for the left team): rcssserver
  // starts the two deepest opponents at the halfway line.
  const double dir = k.side == 'l' ? 1.0 : -1.0;
  double first = 0.0;
  double second = 0.0;
  for (const PlayerState& p : world.players()) {
    if (!p.enabled || p.side == k.side) continue;
    const double x = p.pos.x() * dir;
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, world.ball().pos.x() * dir);
  line_ = line * dir;
  for (std::size_t j = 0; j < world.player_count(); ++j) {
    const PlayerState& p = world.player(j);
    if (!p.enabled || p.side != k.side || p.unum == k.unum) continue;
    if (p.pos.x() * dir > line) candidates_.push_back({j, {line_, p.pos.y()}});
  }
}

std::optional<Eigen::Vector2d> OffsideRule::on_failed_action(const World& world,
                                                             std::size_t i) const {
  if (!params_.use_offside) return std::nullopt;
  const double r = params_.offside_active_area_size;
  for (const Candidate& c : candidates_) {
    if (c.player == i && (world.player(i).pos - world.ball().pos).squaredNorm() < r * r) {
      return c.pos;
    }
  }
  return std::nullopt;
}

}  // namespace icp::sim
