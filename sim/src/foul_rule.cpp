#include "icp/sim/foul_rule.hpp"

#include <cmath>

#include "icp/protocol/angle.hpp"
#include "icp/sim/player_actions.hpp"

namespace icp::sim {

bool draw(Rng& rng, bool noise, double p) {
  if (!noise) return p >= 0.5;
  return rng.uniform(0.0, 1.0) < p;
}

FoulVerdict judge_tackle(const World& world, std::size_t tackler, bool intentional,
                         const std::vector<bool>& dashed, Rng& rng) {
  const protocol::ServerParams& sp = world.params();
  const PlayerState& t = world.player(tackler);
  const BallState& ball = world.ball();
  const Eigen::Vector2d to_ball = ball.pos - t.pos;
  const double ball_angle = std::atan2(to_ball.y(), to_ball.x());
  FoulVerdict v;
  for (std::size_t j = 0; j < world.player_count(); ++j) {
    const PlayerState& p = world.player(j);
    if (!p.enabled || p.side == t.side || !is_kickable(sp, p, ball)) continue;
    bool seen = false;
    if (intentional) {
      v.charged.push_back(j);
      if (draw(rng, sp.noise, sp.foul_detect_probability)) {
        seen = true;
        v.charge = true;
      }
    }
    if (j >= dashed.size() || !dashed[j]) continue;
    Eigen::Vector2d rel = p.pos - t.pos;
    if (rel.squaredNorm() > to_ball.squaredNorm()) continue;  // further than the ball
    const double c = std::cos(-ball_angle);
    const double s = std::sin(-ball_angle);
    rel = Eigen::Vector2d(rel.x() * c - rel.y() * s, rel.x() * s + rel.y() * c);
    if (rel.x() < 0.0 || std::fabs(rel.y()) > 2.0 * sp.player_size) continue;
    const double body_diff =
        std::fabs(protocol::normalize_angle(p.body - protocol::rad2deg(ball_angle)));
    if (body_diff > 90.0) continue;
    if (intentional) {
      if (seen) {
        v.yellow = true;
        if (draw(rng, sp.noise, sp.red_card_probability)) {
          v.yellow = false;
          v.red = true;
        }
      }
    } else if (draw(rng, sp.noise, sp.foul_detect_probability)) {
      v.charge = true;
      if (draw(rng, sp.noise, sp.red_card_probability)) v.yellow = true;
    }
  }
  return v;
}

}  // namespace icp::sim
