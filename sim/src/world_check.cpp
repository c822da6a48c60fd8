#include "icp/sim/world_check.hpp"

#include <cmath>
#include <limits>

#include "icp/protocol/number_format.hpp"

namespace icp::sim {
namespace {

/// Finite also as Box2D's float: beyond FLT_MAX its copy would be infinite.
bool finite(double x) { return std::fabs(x) <= std::numeric_limits<float>::max(); }
bool finite(const Eigen::Vector2d& v) { return finite(v.x()) && finite(v.y()); }

std::string text(const Eigen::Vector2d& v) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict) on the chain of +.
  std::string out = "(";
  out += protocol::format_number(v.x());
  out += ", ";
  out += protocol::format_number(v.y());
  out += ")";
  return out;
}

}  // namespace

std::optional<std::string> non_finite_state(const World& world) {
  const BallState& b = world.ball();
  if (!finite(b.pos)) return "ball position " + text(b.pos);
  if (!finite(b.vel)) return "ball velocity " + text(b.vel);
  for (const PlayerState& p : world.players()) {
    std::string who = "player ";
    who += p.side;
    who += ' ';
    who += std::to_string(p.unum);
    if (!finite(p.pos)) return who + " position " + text(p.pos);
    if (!finite(p.vel)) return who + " velocity " + text(p.vel);
    if (!finite(p.body) || !finite(p.neck)) {
      return who + " direction " + protocol::format_number(p.body) + " neck " +
             protocol::format_number(p.neck);
    }
    if (!finite(p.stamina) || !finite(p.effort) || !finite(p.recovery) || !finite(p.capacity)) {
      return who + " stamina " + protocol::format_number(p.stamina);
    }
  }
  return std::nullopt;
}

}  // namespace icp::sim
