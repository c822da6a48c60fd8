#include "icp/sim/referee.hpp"

#include <cmath>

#include "icp/protocol/angle.hpp"

namespace icp::sim {
namespace {

double sign(double v) { return v < 0.0 ? -1.0 : 1.0; }

bool is_kick_off(protocol::PlayMode m) {
  return m == protocol::PlayMode::KickOffL || m == protocol::PlayMode::KickOffR;
}

}  // namespace

Referee::Referee(const protocol::ServerParams& params, protocol::PlayMode start)
    : params_(params), mode_(start) {}

bool Referee::in_penalty_area(char side, const Eigen::Vector2d& p) const {
  const double goal_x = (side == 'l' ? -1.0 : 1.0) * params_.half_length();
  return std::fabs(p.x() - goal_x) <= params_.penalty_area_length &&
         std::fabs(p.x()) <= params_.half_length() &&
         std::fabs(p.y()) <= params_.penalty_area_width / 2.0;
}

void Referee::call(protocol::PlayMode mode, int time, std::string message) {
  goal_kick_taken_ = false;
  mode_ = mode;
  mode_since_ = time;
  if (message.empty()) message = std::string(protocol::play_mode_name(mode));
  calls_.push_back({time, mode, std::move(message)});
}

std::vector<RefereeCall> Referee::take_calls() {
  std::vector<RefereeCall> out;
  out.swap(calls_);
  return out;
}

void Referee::change_mode(World& world, protocol::PlayMode mode, int time) {
  catcher_.reset();
  call(mode, time);
  if (is_kick_off(mode)) reset_for_kick_off(world);
  if (mode == protocol::PlayMode::DropBall || mode == protocol::PlayMode::PlayOn) {
    world.place_ball(world.ball().pos, world.ball().vel);
  }
  clear_opponents(world);
  have_prev_ball_ = false;
}

bool Referee::may_kick(const World& world, std::size_t i) const {
  switch (mode_) {
    case protocol::PlayMode::BeforeKickOff:
    case protocol::PlayMode::GoalL:
    case protocol::PlayMode::GoalR:
    case protocol::PlayMode::TimeOver:
    case protocol::PlayMode::FirstHalfOver:
    case protocol::PlayMode::Null:
      return false;
    default:
      break;
  }
  if (protocol::is_restart(mode_)) {
    if (catcher_) return *catcher_ == i;
    return world.player(i).side == protocol::play_mode_side(mode_);
  }
  return true;
}

bool Referee::may_move(const World& world, std::size_t i) const {
  if (mode_ == protocol::PlayMode::BeforeKickOff || mode_ == protocol::PlayMode::GoalL ||
      mode_ == protocol::PlayMode::GoalR) {
    return true;
  }
  if (catcher_ && *catcher_ == i) {
    return params_.goalie_max_moves < 0 || world.player(i).goalie_moves < params_.goalie_max_moves;
  }
  return false;
}

void Referee::on_kick(World& world, std::size_t i, int time) {
  (void)world;
  (void)i;
  if (mode_ == protocol::PlayMode::GoalKickL || mode_ == protocol::PlayMode::GoalKickR) {
    // rcssserver: play goes on once the ball has left the penalty area.
    goal_kick_taken_ = true;
    return;
  }
  if (protocol::is_restart(mode_) || mode_ == protocol::PlayMode::DropBall) {
    catcher_.reset();
    call(protocol::PlayMode::PlayOn, time);
  }
}

void Referee::on_catch(World& world, std::size_t i, int time) {
  const PlayerState& g = world.player(i);
  world.place_ball(world.ball().pos, {0.0, 0.0});
  const protocol::PlayMode fk =
      g.side == 'l' ? protocol::PlayMode::FreeKickL : protocol::PlayMode::FreeKickR;
  call(fk, time, std::string(protocol::goalie_catch_ball_name(g.side)));
  catcher_ = i;
  world.player(i).goalie_moves = 0;
}

void Referee::reset_for_kick_off(World& world) {
  world.place_ball({0.0, 0.0});
  for (std::size_t i = 0; i < world.player_count(); ++i) {
    const PlayerState& p = world.player(i);
    if (!p.enabled) continue;
    const double own = -p.side_sign();  // sign of x in the own half
    if (p.pos.x() * own < 0.0)
      world.place_player(i, {-p.pos.x(), p.pos.y()}, Eigen::Vector2d{0, 0});
  }
}

void Referee::clear_opponents(World& world) {
  const char side = protocol::play_mode_side(mode_);
  if (!protocol::is_restart(mode_) || side == 0) return;
  const Eigen::Vector2d ball = world.ball().pos;
  const double r = params_.kick_off_clear_distance;
  if (mode_ == protocol::PlayMode::GoalKickL || mode_ == protocol::PlayMode::GoalKickR) {
    for (std::size_t i = 0; i < world.player_count(); ++i) {
      const PlayerState& p = world.player(i);
      if (!p.enabled || p.side == side || !in_penalty_area(side, p.pos)) continue;
      const double edge =
          (side == 'l' ? -1.0 : 1.0) * (params_.half_length() - params_.penalty_area_length - 0.5);
      world.place_player(i, {edge, p.pos.y()}, Eigen::Vector2d{0.0, 0.0});
    }
  }
  for (std::size_t i = 0; i < world.player_count(); ++i) {
    const PlayerState& p = world.player(i);
    if (!p.enabled || p.side == side) continue;
    Eigen::Vector2d d = p.pos - ball;
    const double dist = d.norm();
    if (dist >= r) continue;
    if (dist < 1e-6) d = Eigen::Vector2d(-p.side_sign() * -1.0, 0.0);
    d.normalize();
    Eigen::Vector2d target = ball + d * (r + 0.01);
    if (is_kick_off(mode_)) {
      // Stay in the own half: x of the own side's sign.
      const double own = -p.side_sign();
      if (target.x() * own < 0.0) target.x() = -target.x();
    }
    const double lim_x = params_.half_length() + params_.pitch_margin - params_.player_size;
    const double lim_y = params_.half_width() + params_.pitch_margin - params_.player_size;
    if (std::fabs(target.x()) > lim_x || std::fabs(target.y()) > lim_y) {
      target = ball - d * (r + 0.01);
    }
    world.place_player(i, target, Eigen::Vector2d{0.0, 0.0});
  }
}

void Referee::check_ball(World& world, int time) {
  const BallState& b = world.ball();
  const double hl = params_.half_length();
  const double hw = params_.half_width();
  const double rs = params_.ball_size;
  const Eigen::Vector2d prev = have_prev_ball_ ? prev_ball_ : b.pos - b.vel / params_.ball_decay;
  const auto toucher = world.last_toucher();
  const char toucher_side = toucher ? world.player(*toucher).side : 0;

  if (std::fabs(b.pos.x()) > hl + rs) {
    const double line = sign(b.pos.x()) * hl;
    double y_cross = b.pos.y();
    const double dx = b.pos.x() - prev.x();
    if (std::fabs(dx) > 1e-9 && std::fabs(prev.x()) <= hl + rs) {
      const double t = (line - prev.x()) / dx;
      if (t >= 0.0 && t <= 1.0) y_cross = prev.y() + t * (b.pos.y() - prev.y());
    }
    const char defender = b.pos.x() > 0.0 ? 'r' : 'l';
    const char attacker = defender == 'r' ? 'l' : 'r';
    if (std::fabs(y_cross) < params_.goal_width / 2.0) {
      const int idx = attacker == 'l' ? 0 : 1;
      ++score_[idx];
      call(attacker == 'l' ? protocol::PlayMode::GoalL : protocol::PlayMode::GoalR, time,
           std::string(attacker == 'l' ? "goal_l_" : "goal_r_") + std::to_string(score_[idx]));
      world.place_ball(b.pos, {0.0, 0.0});
      world.clear_last_toucher();
      return;
    }
    const double ys = sign(b.pos.y());
    if (toucher_side == defender) {
      call(attacker == 'l' ? protocol::PlayMode::CornerKickL : protocol::PlayMode::CornerKickR,
           time);
      world.place_ball({sign(b.pos.x()) * (hl - params_.corner_kick_margin),
                        ys * (hw - params_.corner_kick_margin)});
    } else {
      call(defender == 'l' ? protocol::PlayMode::GoalKickL : protocol::PlayMode::GoalKickR, time);
      world.place_ball(
          {sign(b.pos.x()) * (hl - params_.goal_area_length), ys * params_.goal_area_width / 2.0});
    }
    world.clear_last_toucher();
    clear_opponents(world);
    return;
  }
  if (std::fabs(b.pos.y()) > hw + rs) {
    const double line = sign(b.pos.y()) * hw;
    double x_cross = b.pos.x();
    const double dy = b.pos.y() - prev.y();
    if (std::fabs(dy) > 1e-9) {
      const double t = (line - prev.y()) / dy;
      if (t >= 0.0 && t <= 1.0) x_cross = prev.x() + t * (b.pos.x() - prev.x());
    }
    x_cross = std::clamp(x_cross, -hl, hl);
    const char taker = toucher_side == 'l' ? 'r' : 'l';
    call(taker == 'l' ? protocol::PlayMode::KickInL : protocol::PlayMode::KickInR, time);
    world.place_ball({x_cross, line});
    world.clear_last_toucher();
    clear_opponents(world);
  }
}

void Referee::judge(World& world, int time) {
  if (params_.half_time_cycles > 0 && mode_ != protocol::PlayMode::TimeOver) {
    const int end = params_.half_time_cycles * params_.nr_normal_halfs;
    if (time >= end) {
      call(protocol::PlayMode::TimeOver, time);
      return;
    }
    if (time > 0 && time % params_.half_time_cycles == 0) {
      call(protocol::PlayMode::FirstHalfOver, time);
      world.place_ball({0.0, 0.0});
      return;
    }
  }
  switch (mode_) {
    case protocol::PlayMode::GoalL:
    case protocol::PlayMode::GoalR:
      if (time - mode_since_ >= params_.after_goal_cycles) {
        change_mode(world,
                    mode_ == protocol::PlayMode::GoalL ? protocol::PlayMode::KickOffR
                                                       : protocol::PlayMode::KickOffL,
                    time);
      }
      break;
    case protocol::PlayMode::FirstHalfOver:
      if (time - mode_since_ >= params_.after_goal_cycles) {
        change_mode(world, protocol::PlayMode::KickOffR, time);
      }
      break;
    case protocol::PlayMode::DropBall:
      change_mode(world, protocol::PlayMode::PlayOn, time);
      break;
    case protocol::PlayMode::PlayOn:
      check_ball(world, time);
      break;
    default:
      if (protocol::is_restart(mode_)) {
        if (catcher_) {
          const PlayerState& g = world.player(*catcher_);
          const double a = protocol::deg2rad(g.body);
          const double d = params_.player_size + params_.ball_size;
          world.place_ball(g.pos + Eigen::Vector2d(std::cos(a), std::sin(a)) * d);
        } else if (goal_kick_taken_) {
          const char side = protocol::play_mode_side(mode_);
          if (!in_penalty_area(side, world.ball().pos)) {
            call(protocol::PlayMode::PlayOn, time);
            check_ball(world, time);
            break;
          }
        } else if (world.ball().vel.norm() > 0.0) {
          world.place_ball(world.ball().pos);
        }
        clear_opponents(world);
        if (params_.drop_ball_time > 0 && time - mode_since_ >= params_.drop_ball_time) {
          catcher_.reset();
          call(protocol::PlayMode::DropBall, time);
        }
      }
      break;
  }
  prev_ball_ = world.ball().pos;
  have_prev_ball_ = true;
}

}  // namespace icp::sim
