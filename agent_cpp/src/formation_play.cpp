#include "icp/agent/formation_play.hpp"

#include <limits>

#include "icp/agent/abilities/ball_sender.hpp"
#include "icp/agent/abilities/coarse.hpp"

namespace icp::agent {
namespace {

const Vec2 kOppGoal(52.5, 0.0);

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-9), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// Cycles until `p` could be at the ball, running straight at top speed.
int cycles_to_ball(const WorldModel& wm, const PlayerState& p) {
  const protocol::ServerParams& sp = wm.params();
  constexpr int kHorizon = 60;
  for (int k = 0; k <= kHorizon; ++k) {
    const double gap = (wm.ball_pos_in(k) - p.pos).norm() - sp.kickable_distance();
    if (gap <= k * sp.player_speed_max) return k;
  }
  return kHorizon + 1 + static_cast<int>((wm.ball().pos - p.pos).norm());
}

bool in_own_penalty_area(const WorldModel& wm, const Vec2& p) {
  const protocol::ServerParams& sp = wm.params();
  return p.x() <= -sp.half_length() + sp.penalty_area_length &&
         std::fabs(p.y()) <= 0.5 * sp.penalty_area_width;
}

}  // namespace

bool FormationPlay::should_catch(const WorldModel& wm, int last_catch_cycle) {
  const PlayerState* me = wm.self();
  if (me == nullptr || !me->goalie || wm.playmode() != "play_on") return false;
  const protocol::ServerParams& sp = wm.params();
  if (wm.cycle() - last_catch_cycle < sp.catch_ban_cycle) return false;
  if (wm.last_kicker() > 0) return false;  // a teammate's kick: a back pass
  const Vec2 ball = wm.ball().pos;
  // The catch area is catchable_area_l long along the catch direction.
  return in_own_penalty_area(wm, ball) &&
         (ball - me->pos).norm() <= sp.catchable_area_l - 0.1;
}

bool FormationPlay::ours_to_play(const std::string& pm) {
  if (pm == "play_on") return true;
  const std::string own = "_own";
  return pm.size() > own.size() && pm.compare(pm.size() - own.size(), own.size(), own) == 0 &&
         pm != "goal_own" && pm != "time_over";
}

int FormationPlay::chaser(const WorldModel& wm) {
  int best = 0;
  int best_cycles = std::numeric_limits<int>::max();
  const bool rolling = wm.ball().vel.norm() > 0.3;
  for (const PlayerState& p : wm.players()) {
    if (!p.own_team) continue;
    if (rolling && p.id() == wm.last_kicker()) continue;
    if (p.goalie && !in_own_penalty_area(wm, wm.ball().pos)) continue;  // it keeps the goal
    const int k = cycles_to_ball(wm, p);
    if (k < best_cycles || (k == best_cycles && p.unum < best)) {
      best = p.unum;
      best_cycles = k;
    }
  }
  return best;
}

std::unique_ptr<Ability> FormationPlay::choose_kick(const WorldModel& wm) {
  const Vec2 ball = wm.ball().pos;
  if ((ball - kOppGoal).norm() < 25.0) return std::make_unique<GoalShot>();
  const PlayerState* me = wm.self();
  const PlayerState* target = nullptr;
  for (const PlayerState& t : wm.players()) {
    if (!t.own_team || (me != nullptr && t.unum == me->unum)) continue;
    const double d = (t.pos - ball).norm();
    if (d < 8.0 || d > 30.0 || t.pos.x() < ball.x() - 5.0) continue;
    bool open = true;
    for (const PlayerState& o : wm.players()) {
      if (o.own_team) continue;
      if ((o.pos - t.pos).norm() < 4.0 || distance_to_segment(o.pos, ball, t.pos) < 2.0)
        open = false;
    }
    if (open && (target == nullptr || t.pos.x() > target->pos.x())) target = &t;
  }
  if (target != nullptr) return std::make_unique<DirectPass>(target->unum, 1.0);
  const Vec2 aim(kOppGoal.x(), 0.5 * ball.y());
  Vec2 to = ball + 25.0 * (aim - ball).normalized();
  to = Vec2(std::min(to.x(), 50.0), std::clamp(to.y(), -30.0, 30.0));
  return std::make_unique<KickTo>(to, 1.0);
}

BodyCommand FormationPlay::step(const WorldModel& wm) {
  const PlayerState* me = wm.self();
  if (me == nullptr) return BodyCommand{};
  const std::string& pm = wm.playmode();
  const bool ours = ours_to_play(pm);
  if (restart_kick_cycle_ >= 0) {
    // Held back until someone else has played the ball (or it has long gone).
    const PlayerState* owner = wm.ball_owner();
    // (From the cycle after the kick: only then does the world show it.)
    if (wm.cycle() > restart_kick_cycle_ + 1 &&
        ((wm.last_kicker() != 0 && wm.last_kicker() != me->id()) ||
         (owner != nullptr && owner->id() != me->id()) || wm.cycle() - restart_kick_cycle_ > 50))
      restart_kick_cycle_ = -1;
  }
  const bool held_back = restart_kick_cycle_ >= 0;
  if (should_catch(wm, last_catch_cycle_)) {
    last_catch_cycle_ = wm.cycle();
    last_ = Choice::kCatch;
    return protocol::CatchCmd{normalize_angle(direction_of(wm.ball().pos - me->pos) - me->body)};
  }
  if (me->kickable && ours && !held_back) {
    if (!kick_) {
      kick_ = choose_kick(wm);
      kick_takes_restart_ = pm != "play_on";
    }
    const AbilityStep s = kick_->step(wm);
    if (s.status != AbilityStep::kRunning) kick_.reset();
    if (s.status != AbilityStep::kFailed) {
      if (kick_takes_restart_ && s.status == AbilityStep::kDone) restart_kick_cycle_ = wm.cycle();
      last_ = Choice::kKick;
      return s.command;
    }
  } else {
    kick_.reset();
  }
  if (ours && !held_back && chaser(wm) == me->unum) {
    Intercept intercept;
    const AbilityStep s = intercept.step(wm);
    if (s.status == AbilityStep::kRunning) {
      last_ = Choice::kIntercept;
      return s.command;
    }
  }
  last_ = Choice::kPosition;
  return position_.step(wm).command;
}

}  // namespace icp::agent
