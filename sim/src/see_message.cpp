#include "icp/sim/see_message.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "icp/protocol/server_message_printer.hpp"
#include "icp/sim/player_actions.hpp"

namespace icp::sim {
namespace {

constexpr double kEps = 1.0e-10;

double quantize(double v, double q) { return std::rint(v / q) * q; }
double angle_of(const Eigen::Vector2d& v) { return protocol::rad2deg(std::atan2(v.y(), v.x())); }
int deg(double d) { return static_cast<int>(std::lround(d)); }

/// An object seen by name, distance and direction only.
protocol::SeenObject seen(std::string name, double dist, double dir) {
  protocol::SeenObject o;
  o.name = std::move(name);
  o.dist = dist;
  o.dir = deg(dir);
  return o;
}

std::vector<Landmark> build_landmarks() {
  std::vector<Landmark> f;
  auto add = [&](const std::string& n, double x, double y, bool goal = false) {
    f.push_back({n, {x, y}, goal});
  };
  add("g l", -52.5, 0.0, true);
  add("g r", 52.5, 0.0, true);
  add("f c", 0.0, 0.0);
  add("f c t", 0.0, -34.0);
  add("f c b", 0.0, 34.0);
  add("f l t", -52.5, -34.0);
  add("f l b", -52.5, 34.0);
  add("f r t", 52.5, -34.0);
  add("f r b", 52.5, 34.0);
  add("f p l t", -36.0, -20.16);
  add("f p l c", -36.0, 0.0);
  add("f p l b", -36.0, 20.16);
  add("f p r t", 36.0, -20.16);
  add("f p r c", 36.0, 0.0);
  add("f p r b", 36.0, 20.16);
  add("f g l t", -52.5, -7.01);
  add("f g l b", -52.5, 7.01);
  add("f g r t", 52.5, -7.01);
  add("f g r b", 52.5, 7.01);
  add("f t 0", 0.0, -39.0);
  add("f b 0", 0.0, 39.0);
  add("f l 0", -57.5, 0.0);
  add("f r 0", 57.5, 0.0);
  for (int k = 10; k <= 50; k += 10) {
    add("f t l " + std::to_string(k), -k, -39.0);
    add("f t r " + std::to_string(k), k, -39.0);
    add("f b l " + std::to_string(k), -k, 39.0);
    add("f b r " + std::to_string(k), k, 39.0);
  }
  for (int k = 10; k <= 30; k += 10) {
    add("f l t " + std::to_string(k), -57.5, -k);
    add("f l b " + std::to_string(k), -57.5, k);
    add("f r t " + std::to_string(k), 57.5, -k);
    add("f r b " + std::to_string(k), 57.5, k);
  }
  return f;
}

/// True with probability `prob` (clamped to [0, 1]).
bool decide(double prob, Rng& rng) {
  if (prob >= 1.0) return true;
  if (prob <= 0.0) return false;
  return rng.uniform(0.0, 1.0) < prob;
}

}  // namespace

const std::vector<Landmark>& landmarks() {
  static const std::vector<Landmark> all = build_landmarks();
  return all;
}

double quantize_distance(double dist, double qstep) {
  return quantize(std::exp(quantize(std::log(dist + kEps), qstep)), 0.1);
}

std::string format_see(const Game& game, std::size_t self, const VisualParams& vp, Rng& rng) {
  const World& w = game.world();
  const PlayerState& me = w.player(self);
  const double head = me.body + me.neck;
  const double half_angle = vp.visible_angle *
                            (me.view_width == 0   ? 0.5
                             : me.view_width == 2 ? 2.0
                                                  : 1.0) /
                            2.0;
  protocol::SeeMessage see;
  see.time = game.time();
  std::vector<protocol::SeenObject>& s = see.objects;

  // Relative direction (degrees, from the head) and distance of a point.
  auto rel = [&](const Eigen::Vector2d& p, double& dist, double& dir) {
    const Eigen::Vector2d d = p - me.pos;
    dist = d.norm();
    dir = normalize_angle(angle_of(d) - head);
  };
  // Distance and direction changes of a moving object (rcssserver's calcVel).
  auto changes = [&](const Eigen::Vector2d& pos, const Eigen::Vector2d& vel, double dist,
                     double qdist, double& dist_chg, double& dir_chg) {
    dist_chg = dir_chg = 0.0;
    if (dist == 0.0) return;
    const Eigen::Vector2d v = vel - me.vel;
    const Eigen::Vector2d e = (pos - me.pos) / dist;
    const double dc = v.x() * e.x() + v.y() * e.y();
    const double ac = 180.0 / std::numbers::pi * (v.y() * e.x() - v.x() * e.y()) / dist;
    dir_chg = ac == 0.0 ? 0.0 : quantize(ac, vp.quantize_step_dir);
    dist_chg = qdist * quantize(dc / dist, 0.02);
  };

  for (const Landmark& f : landmarks()) {
    double dist = 0.0, dir = 0.0;
    rel(f.pos, dist, dir);
    if (std::fabs(dir) < half_angle) {
      s.push_back(seen(f.name, quantize_distance(dist, vp.quantize_step_l), dir));
    } else if (dist <= vp.visible_distance) {
      s.push_back(seen(f.goal ? "G" : "F", quantize_distance(dist, vp.quantize_step_l), dir));
    }
  }

  {
    const BallState& b = w.ball();
    double dist = 0.0, dir = 0.0;
    rel(b.pos, dist, dir);
    const double q = quantize_distance(dist, vp.quantize_step);
    if (std::fabs(dir) < half_angle) {
      const double prob = (q - vp.unum_far_length) / (vp.unum_too_far_length - vp.unum_far_length);
      protocol::SeenObject o = seen("b", q, dir);
      if (!decide(prob, rng)) {
        double dc = 0.0, ac = 0.0;
        changes(b.pos, b.vel, dist, q, dc, ac);
        o.dist_chg = dc;
        o.dir_chg = ac;
      }
      s.push_back(std::move(o));
    } else if (dist <= vp.visible_distance) {
      s.push_back(seen("B", q, dir));
    }
  }

  for (std::size_t i = 0; i < w.player_count(); ++i) {
    const PlayerState& p = w.player(i);
    if (i == self || !p.enabled) continue;
    double dist = 0.0, dir = 0.0;
    rel(p.pos, dist, dir);
    const double q = quantize_distance(dist, vp.quantize_step);
    if (std::fabs(dir) < half_angle) {
      const std::string team = game.team_name(p.side).empty() ? "null" : game.team_name(p.side);
      const double tprob = (q - vp.team_far_length) / (vp.team_too_far_length - vp.team_far_length);
      protocol::SeenObject o = seen("p", q, dir);
      if (decide(tprob, rng)) {
        s.push_back(std::move(o));
        continue;
      }
      o.team = team;
      const double uprob = (q - vp.unum_far_length) / (vp.unum_too_far_length - vp.unum_far_length);
      if (decide(uprob, rng)) {
        s.push_back(std::move(o));
        continue;
      }
      double dc = 0.0, ac = 0.0;
      changes(p.pos, p.vel, dist, q, dc, ac);
      o.unum = p.unum;
      o.goalie = p.goalie;
      o.dist_chg = dc;
      o.dir_chg = ac;
      o.body_dir = deg(normalize_angle(p.body - head));
      o.head_dir = deg(normalize_angle(p.body + p.neck - head));
      s.push_back(std::move(o));
    } else if (dist <= vp.visible_distance) {
      s.push_back(seen("P", q, dir));
    }
  }

  // The nearest line along the line of sight (rcssserver sends one from
  // inside the field): its distance along the sight and the angle to it.
  struct Line {
    const char* name;
    double normal;  ///< outward normal direction, degrees
    double offset;  ///< signed distance from the player to the line along the normal
  };
  const double hl = game.params().half_length();
  const double hw = game.params().half_width();
  const Line lines[4] = {{"l l", 180.0, me.pos.x() + hl},
                         {"l r", 0.0, hl - me.pos.x()},
                         {"l t", -90.0, me.pos.y() + hw},
                         {"l b", 90.0, hw - me.pos.y()}};
  const Line* best = nullptr;
  double best_dist = 0.0, best_ang = 0.0;
  for (const Line& l : lines) {
    const double ang = normalize_angle(l.normal - head);
    if (std::fabs(ang) >= 90.0 || l.offset <= 0.0) continue;
    const double d = l.offset / std::cos(protocol::deg2rad(ang));
    if (best == nullptr || d < best_dist) {
      best = &l;
      best_dist = d;
      best_ang = ang;
    }
  }
  if (best != nullptr) {
    const double dir = best_ang > 0.0 ? best_ang - 90.0 : best_ang + 90.0;
    s.push_back(seen(best->name, quantize_distance(std::fabs(best_dist), vp.quantize_step_l), dir));
  }
  return protocol::format_server_message(see);
}

}  // namespace icp::sim
