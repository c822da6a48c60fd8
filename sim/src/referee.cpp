#include "icp/sim/referee.hpp"

#include <cmath>

#include "icp/protocol/angle.hpp"
#include "icp/sim/field_areas.hpp"
#include "icp/sim/foul_rule.hpp"

namespace icp::sim {
namespace {

using protocol::PlayMode;

double sign(double v) { return v < 0.0 ? -1.0 : 1.0; }

bool is_kick_off(PlayMode m) { return m == PlayMode::KickOffL || m == PlayMode::KickOffR; }
bool is_goal_kick(PlayMode m) { return m == PlayMode::GoalKickL || m == PlayMode::GoalKickR; }
char other(char side) { return side == 'l' ? 'r' : 'l'; }
PlayMode sided(char side, PlayMode left, PlayMode right) { return side == 'l' ? left : right; }

}  // namespace

Referee::Referee(const protocol::ServerParams& params, PlayMode start, std::uint64_t seed)
    : params_(params),
      mode_(start),
      offside_(params),
      rng_(seed * 0x9E3779B97F4A7C15ull + 7u) {}

bool Referee::in_penalty_area(char side, const Eigen::Vector2d& p) const {
  const double goal_x = (side == 'l' ? -1.0 : 1.0) * params_.half_length();
  return std::fabs(p.x() - goal_x) <= params_.penalty_area_length &&
         std::fabs(p.x()) <= params_.half_length() &&
         std::fabs(p.y()) <= params_.penalty_area_width / 2.0;
}

void Referee::call(PlayMode mode, int time, std::string message) {
  goal_kick_taken_ = false;
  if (mode != mode_) pause_cycles_ = 0;
  mode_ = mode;
  mode_since_ = time;
  // What rcssserver's referees forget when play stops (playModeChange).
  free_kick_.on_mode_change(mode);
  if (mode != PlayMode::PlayOn) {
    offside_.clear();
    back_pass_.clear();
  }
  if (mode == PlayMode::IndFreeKickL || mode == PlayMode::IndFreeKickR) {
    indirect_ = true;
    indirect_kicker_.reset();
  } else if (mode != PlayMode::PlayOn && mode != PlayMode::DropBall) {
    indirect_ = false;
    indirect_kicker_.reset();
  }
  if (message.empty()) message = std::string(protocol::play_mode_name(mode));
  calls_.push_back({time, mode, std::move(message)});
}

void Referee::restart_at(World& world, PlayMode mode, const Eigen::Vector2d& pos, int time,
                         std::string message) {
  world.place_ball(pos, {0.0, 0.0});
  catcher_.reset();
  call(mode, time, std::move(message));
}

std::vector<RefereeCall> Referee::take_calls() {
  std::vector<RefereeCall> out;
  out.swap(calls_);
  return out;
}

void Referee::change_mode(World& world, PlayMode mode, int time) {
  catcher_.reset();
  call(mode, time);
  if (is_kick_off(mode)) reset_for_kick_off(world);
  if (mode == PlayMode::DropBall || mode == PlayMode::PlayOn) {
    world.place_ball(world.ball().pos, world.ball().vel);
  }
  clear_opponents(world);
  have_prev_ball_ = false;
}

bool Referee::may_kick(const World& world, std::size_t i) const {
  switch (mode_) {
    case PlayMode::BeforeKickOff:
    case PlayMode::GoalL:
    case PlayMode::GoalR:
    case PlayMode::TimeOver:
    case PlayMode::FirstHalfOver:
    case PlayMode::Null:
      return false;
    default:
      break;
  }
  if (protocol::offence_side(mode_) != 0) return false;
  if (protocol::is_restart(mode_)) {
    if (catcher_) return *catcher_ == i;
    return world.player(i).side == protocol::play_mode_side(mode_);
  }
  return true;
}

bool Referee::may_move(const World& world, std::size_t i) const {
  if (mode_ == PlayMode::BeforeKickOff || mode_ == PlayMode::GoalL || mode_ == PlayMode::GoalR) {
    return true;
  }
  if (catcher_ && *catcher_ == i) {
    return params_.goalie_max_moves < 0 || world.player(i).goalie_moves < params_.goalie_max_moves;
  }
  return false;
}

void Referee::apply(World& world, FreeKickRule::Verdict v, std::size_t i, int time) {
  switch (v) {
    case FreeKickRule::Verdict::None:
      break;
    case FreeKickRule::Verdict::PlayOn:
      if (is_goal_kick(mode_)) break;
      catcher_.reset();
      call(PlayMode::PlayOn, time);
      break;
    case FreeKickRule::Verdict::GoalKickAgain: {
      // An opponent played the ball before it left the area: the goal kick again.
      const char side = protocol::play_mode_side(mode_);
      const double x = (side == 'l' ? -1.0 : 1.0) * (params_.half_length() - params_.goal_area_length);
      restart_at(world, mode_, {x, sign(world.ball().pos.y()) * params_.goal_area_width / 2.0},
                 time);
      clear_opponents(world);
      break;
    }
    case FreeKickRule::Verdict::Fault:
      call_free_kick_fault(world, i, time);
      break;
  }
}

void Referee::ball_played(World& world, std::size_t i, int time, double accel_r, bool touch) {
  const PlayMode before = mode_;
  // rcssserver's referees in their order: offside, free kick, touch, catch.
  if (auto at = offside_.on_ball_played(world, i, mode_, time, accel_r)) {
    call_offside(world, *at, time);
    return;
  }
  const auto verdict = touch ? free_kick_.on_touch(world, i, mode_) : free_kick_.on_kick(world, i, mode_);
  if (!touch && is_goal_kick(mode_) && verdict != FreeKickRule::Verdict::GoalKickAgain) {
    // rcssserver: play goes on once the ball has left the penalty area.
    goal_kick_taken_ = true;
  }
  apply(world, verdict, i, time);
  if (protocol::offence_side(mode_) != 0 && mode_ != before) return;
  if (std::fabs(world.ball().pos.x()) <= params_.half_length() + params_.ball_size) {
    if (mode_ == PlayMode::PlayOn && indirect_kicker_ && *indirect_kicker_ != i) {
      indirect_ = false;
      indirect_kicker_.reset();
    }
    if (indirect_) indirect_kicker_ = i;
  }
  if (touch) {
    back_pass_.on_touch(world, i);
  } else {
    back_pass_.on_kick(world, i, time);
  }
}

void Referee::on_kick(World& world, std::size_t i, int time, double accel_r) {
  ball_played(world, i, time, accel_r, false);
}

void Referee::on_tackle(World& world, std::size_t i, int time, double accel_r, bool intentional,
                        const std::vector<bool>& dashed) {
  ball_played(world, i, time, accel_r, false);
  if (protocol::offence_side(mode_) != 0) return;
  const FoulVerdict v = judge_tackle(world, i, intentional, dashed, rng_);
  for (std::size_t j : v.charged) {
    world.player(j).foul_cycles = params_.foul_cycles;
  }
  if (!v.charge && !v.yellow && !v.red) return;
  call_foul(world, i, time);
  const PlayerState& t = world.player(i);
  const std::string who = std::string(1, t.side) + "_" + std::to_string(t.unum);
  if (v.red || (v.yellow && t.card == Card::Yellow)) {
    if (!v.red) calls_.push_back({time, mode_, "yellow_card_" + who});
    calls_.push_back({time, mode_, "red_card_" + who});
    send_off(world, i, time);
  } else if (v.yellow) {
    calls_.push_back({time, mode_, "yellow_card_" + who});
    world.player(i).card = Card::Yellow;
    world.player(i).flags |= kStateYellowCard;
  }
}

void Referee::on_failed_kick(World& world, std::size_t i, int time) {
  if (mode_ != PlayMode::PlayOn) return;
  if (auto at = offside_.on_failed_action(world, i)) call_offside(world, *at, time);
}

void Referee::on_touches(World& world, int time) {
  for (std::size_t i : world.touched()) {
    if (catcher_ && *catcher_ == i) continue;
    ball_played(world, i, time, 0.0, true);
  }
}

void Referee::on_catch(World& world, std::size_t i, int time) {
  const PlayerState& g = world.player(i);
  // rcssserver: the catch first counts as the goalie touching the ball.
  if (auto at = offside_.on_ball_played(world, i, mode_, time, 0.0)) {
    call_offside(world, *at, time);
    return;
  }
  apply(world, free_kick_.on_touch(world, i, mode_), i, time);
  back_pass_.on_touch(world, i);
  if (protocol::offence_side(mode_) != 0) return;
  if (!field::in_penalty_area(params_, g.side, world.ball().pos)) {
    call_catch_fault(world, g.side, time);
    return;
  }
  if (auto passer = back_pass_.on_catch(world, i, time)) {
    world.player(*passer).flags |= kStateBackPass;
    Eigen::Vector2d pos = field::truncate_to_pitch(params_, world.ball().pos);
    pos = field::move_out_of_goal_area(params_, g.side, pos);
    restart_at(world, sided(g.side, PlayMode::BackPassL, PlayMode::BackPassR), pos, time);
    return;
  }
  back_pass_.clear();
  world.place_ball(world.ball().pos, {0.0, 0.0});
  call(sided(g.side, PlayMode::FreeKickL, PlayMode::FreeKickR), time,
       std::string(protocol::goalie_catch_ball_name(g.side)));
  catcher_ = i;
  world.player(i).goalie_moves = 0;
}

void Referee::call_offside(World& world, Eigen::Vector2d at, int time) {
  const char side = offside_.last_kicker_side();
  if (side == 0) return;
  const double hl = params_.half_length();
  const double hw = params_.half_width();
  const double m = params_.corner_kick_margin;
  const double ga_x = hl - params_.goal_area_length;
  const bool in_goal_area_y = std::fabs(at.y()) <= params_.goal_area_width / 2.0;
  Eigen::Vector2d pos = at;
  if (at.x() > hl || (at.x() >= ga_x && in_goal_area_y)) {
    pos = {ga_x, sign(at.y()) * params_.goal_area_width / 2.0};
  } else if (at.x() < -hl || (at.x() <= -ga_x && in_goal_area_y)) {
    pos = {-ga_x, sign(at.y()) * params_.goal_area_width / 2.0};
  } else if (std::fabs(at.x()) > hl - m || std::fabs(at.y()) > hw - m) {
    // rcssserver's nearest edge of the field less the corner kick margin.
    const double dx = hl - m - std::fabs(at.x());
    const double dy = hw - m - std::fabs(at.y());
    if (std::fabs(dx) < std::fabs(dy)) {
      pos = {sign(at.x()) * (hl - m), std::clamp(at.y(), -(hw - m), hw - m)};
    } else {
      pos = {std::clamp(at.x(), -(hl - m), hl - m), sign(at.y()) * (hw - m)};
    }
  }
  offside_at_ = pos;
  restart_at(world, sided(side, PlayMode::OffsideL, PlayMode::OffsideR), pos, time);
}

void Referee::call_free_kick_fault(World& world, std::size_t kicker, int time) {
  const char side = world.player(kicker).side;
  world.player(kicker).flags |= kStateFreeKickFault;
  Eigen::Vector2d pos = field::truncate_to_pitch(params_, world.ball().pos);
  pos = field::move_out_of_penalty(params_, side, pos);
  restart_at(world, sided(side, PlayMode::FreeKickFaultL, PlayMode::FreeKickFaultR), pos, time);
}

void Referee::call_catch_fault(World& world, char side, int time) {
  Eigen::Vector2d pos = field::truncate_to_pitch(params_, world.ball().pos);
  pos = field::move_out_of_penalty(params_, side, pos);
  restart_at(world, sided(side, PlayMode::CatchFaultL, PlayMode::CatchFaultR), pos, time);
}

void Referee::call_foul(World& world, std::size_t tackler, int time) {
  const char side = world.player(tackler).side;
  Eigen::Vector2d pos = field::truncate_to_pitch(params_, world.player(tackler).pos);
  pos = field::move_out_of_goal_area(params_, 0, pos);
  pos = field::move_out_of_penalty(params_, other(side), pos);
  restart_at(world, sided(side, PlayMode::FoulChargeL, PlayMode::FoulChargeR), pos, time);
}

void Referee::send_off(World& world, std::size_t i, int time) {
  (void)time;
  PlayerState& p = world.player(i);
  p.card = Card::Red;
  p.flags = kStateDisable | kStateRedCard;
  if (catcher_ && *catcher_ == i) catcher_.reset();
  // rcssserver parks a discarded player beside the field.
  world.place_player(i, {-p.unum * 3.0 * p.side_sign(), -params_.half_width() - 3.0},
                     Eigen::Vector2d{0.0, 0.0});
  world.set_enabled(i, false);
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
  if (is_goal_kick(mode_)) {
    // rcssserver's placePlayersForGoalkick: opponents to the nearest edge of
    // the penalty area grown by their size, never behind the goal line.
    const double hl = params_.half_length();
    const double s = params_.player_size;
    const double dir = side == 'l' ? -1.0 : 1.0;
    const double inner = hl - params_.penalty_area_length - s;  // |x| of the front edge
    const double outer = hl + s;
    const double half_w = params_.penalty_area_width / 2.0 + s;
    for (std::size_t i = 0; i < world.player_count(); ++i) {
      const PlayerState& p = world.player(i);
      const double ax = p.pos.x() * dir;
      if (!p.enabled || p.side == side || ax < inner || ax > outer ||
          std::fabs(p.pos.y()) > half_w) {
        continue;
      }
      const double to_v = std::min(ax - inner, outer - ax);
      const double to_h = half_w - std::fabs(p.pos.y());
      Eigen::Vector2d to = p.pos;
      if (to_v < to_h) {
        to.x() = dir * (ax - inner < outer - ax ? inner : outer);
      } else {
        to.y() = sign(p.pos.y()) * half_w;
      }
      if (to.x() * dir >= hl) to.x() = dir * (hl - params_.penalty_area_length - s);
      world.place_player(i, to, Eigen::Vector2d{0.0, 0.0});
    }
  }
  clear_players_from_ball(world, other(side));
}

void Referee::clear_players_from_ball(World& world, char side) {
  const Eigen::Vector2d ball = world.ball().pos;
  const char fouler = mode_ == PlayMode::FoulChargeL ? 'l' : mode_ == PlayMode::FoulChargeR ? 'r' : 0;
  const bool back_pass = mode_ == PlayMode::BackPassL || mode_ == PlayMode::BackPassR;
  // rcssserver: 5.5 m at a back pass or a foul in the offender's area, else 9.15 m.
  const double clear = back_pass || (fouler != 0 && field::in_penalty_area(params_, fouler, ball))
                           ? params_.goal_area_length
                           : params_.kick_off_clear_distance;
  // At indirect free kicks a defender may stand on its goal line.
  const bool indirect = back_pass || fouler != 0 || mode_ == PlayMode::IndFreeKickL ||
                        mode_ == PlayMode::IndFreeKickR;
  const double hl = params_.half_length();
  const double lim_x = hl + params_.pitch_margin - params_.player_size;
  const double lim_y = params_.half_width() + params_.pitch_margin - params_.player_size;
  for (std::size_t i = 0; i < world.player_count(); ++i) {
    const PlayerState& p = world.player(i);
    if (!p.enabled || (side != 0 && p.side != side)) continue;
    if (indirect && std::fabs(p.pos.x()) >= hl) continue;
    const double r = clear + params_.player_size;
    Eigen::Vector2d d = p.pos - ball;
    const double dist = d.norm();
    if (dist > r) continue;
    if (dist < 1e-6) d = Eigen::Vector2d(-p.side_sign(), 0.0);
    d.normalize();
    Eigen::Vector2d target = ball + d * (r + 1e-5);
    if (is_kick_off(mode_)) {
      // Stay in the own half: x of the own side's sign.
      const double own = -p.side_sign();
      if (target.x() * own < 0.0) target.x() = -target.x();
    }
    if (indirect && std::fabs(target.x()) > hl && std::fabs(d.x()) > 1e-9) {
      // Onto the goal line along the same ray.
      const double gx = sign(target.x()) * hl;
      target = ball + d * ((gx - ball.x()) / d.x());
    }
    if (std::fabs(target.x()) > lim_x || std::fabs(target.y()) > lim_y) {
      target = ball - d * (r + 1e-5);
    }
    world.place_player(i, target, Eigen::Vector2d{0.0, 0.0});
  }
}

void Referee::keep_offside_players_back(World& world) {
  // rcssserver's checkPlayerAfterOffside: the offenders leave a 2.5 m circle
  // round the free kick and go back offside_kick_margin behind the line.
  const char side = protocol::offence_side(mode_);
  const double dir = side == 'l' ? 1.0 : -1.0;
  const double hl = params_.half_length();
  const double hw = params_.half_width();
  for (std::size_t i = 0; i < world.player_count(); ++i) {
    const PlayerState& p = world.player(i);
    if (!p.enabled || p.side != side) continue;
    Eigen::Vector2d to = p.pos;
    Eigen::Vector2d d = to - offside_at_;
    if (d.norm() <= 2.5) {
      if (d.squaredNorm() == 0.0) d = Eigen::Vector2d(1e-10, 1e-10);
      to = offside_at_ + d.normalized() * 2.5;
    }
    // The own side of the line, from the own goal line (x = -hl for the left) to the line.
    const double ax = to.x() * dir;
    const double line = offside_at_.x() * dir;
    const bool in_field = ax >= -hl && ax <= line && std::fabs(to.y()) <= hw;
    if (!in_field) {
      const double edge = std::fabs(ax + hl) < std::fabs(ax - line) ? -hl : line;
      to = {dir * (edge - params_.offside_kick_margin), std::clamp(to.y(), -hw, hw)};
    }
    if (to != p.pos) world.place_player(i, to, Eigen::Vector2d{0.0, 0.0});
  }
}

void Referee::after_pause(World& world, int time) {
  const char side = protocol::offence_side(mode_);
  ++pause_cycles_;
  if (mode_ == PlayMode::OffsideL || mode_ == PlayMode::OffsideR) keep_offside_players_back(world);
  if (pause_cycles_ > kPauseCycles - kClearCycles) clear_players_from_ball(world, side);
  if (pause_cycles_ <= kPauseCycles) return;
  const char taker = other(side);
  bool indirect = mode_ == PlayMode::BackPassL || mode_ == PlayMode::BackPassR;
  if ((mode_ == PlayMode::FoulChargeL || mode_ == PlayMode::FoulChargeR) &&
      field::in_penalty_area(params_, side, world.ball().pos)) {
    indirect = true;
  }
  call(indirect ? sided(taker, PlayMode::IndFreeKickL, PlayMode::IndFreeKickR)
                : sided(taker, PlayMode::FreeKickL, PlayMode::FreeKickR),
       time);
  clear_opponents(world);
}

bool Referee::check_goal(World& world, int time, const Eigen::Vector2d& prev) {
  const BallState& b = world.ball();
  const double hl = params_.half_length();
  const double rs = params_.ball_size;
  // rcssserver's crossGoalLine: the ball went from the field over the line
  // x = +-(half length + ball radius) between the posts.
  if (indirect_ || std::fabs(b.pos.x()) <= hl + rs || std::fabs(prev.x()) > hl + rs) return false;
  if (b.pos.x() == prev.x()) return false;
  const double line = sign(b.pos.x()) * (hl + rs);
  const double y = prev.y() + (b.pos.y() - prev.y()) * (line - prev.x()) / (b.pos.x() - prev.x());
  if (std::fabs(y) > params_.goal_width / 2.0 + params_.goal_post_radius) return false;
  const char attacker = b.pos.x() > 0.0 ? 'l' : 'r';
  const int idx = attacker == 'l' ? 0 : 1;
  ++score_[idx];
  call(sided(attacker, PlayMode::GoalL, PlayMode::GoalR), time,
       std::string(attacker == 'l' ? "goal_l_" : "goal_r_") + std::to_string(score_[idx]));
  world.place_ball(b.pos, {0.0, 0.0});
  world.clear_last_toucher();
  return true;
}

void Referee::check_ball(World& world, int time) {
  const BallState& b = world.ball();
  const double hl = params_.half_length();
  const double hw = params_.half_width();
  const double rs = params_.ball_size;
  const Eigen::Vector2d prev = have_prev_ball_ ? prev_ball_ : b.pos - b.vel / params_.ball_decay;
  if (check_goal(world, time, prev)) return;
  const auto toucher = world.last_toucher();
  const char toucher_side = toucher ? world.player(*toucher).side : 0;

  if (std::fabs(b.pos.x()) > hl + rs) {
    const char defender = b.pos.x() > 0.0 ? 'r' : 'l';
    const char attacker = other(defender);
    const double ys = sign(b.pos.y());
    if (toucher_side == defender) {
      restart_at(world, sided(attacker, PlayMode::CornerKickL, PlayMode::CornerKickR),
                 {sign(b.pos.x()) * (hl - params_.corner_kick_margin),
                  ys * (hw - params_.corner_kick_margin)},
                 time);
    } else {
      restart_at(world, sided(defender, PlayMode::GoalKickL, PlayMode::GoalKickR),
                 {sign(b.pos.x()) * (hl - params_.goal_area_length), ys * params_.goal_area_width / 2.0},
                 time);
    }
    world.clear_last_toucher();
    clear_opponents(world);
    return;
  }
  if (std::fabs(b.pos.y()) > hw + rs) {
    // rcssserver's awardKickIn: where the ball is, back on the pitch.
    const Eigen::Vector2d at = field::truncate_to_pitch(params_, b.pos);
    if (toucher_side == 0) {
      // Nobody touched it: rcssserver drops the ball there.
      restart_at(world, PlayMode::DropBall, field::move_out_of_penalty(params_, 0, at), time);
      call(PlayMode::PlayOn, time);
      return;
    }
    restart_at(world, sided(other(toucher_side), PlayMode::KickInL, PlayMode::KickInR), at, time);
    world.clear_last_toucher();
    clear_opponents(world);
  }
}

void Referee::judge(World& world, int time) {
  if (params_.half_time_cycles > 0 && mode_ != PlayMode::TimeOver) {
    const int end = params_.half_time_cycles * params_.nr_normal_halfs;
    if (time >= end) {
      call(PlayMode::TimeOver, time);
      return;
    }
    if (time > 0 && time % params_.half_time_cycles == 0) {
      call(PlayMode::FirstHalfOver, time);
      world.place_ball({0.0, 0.0});
      return;
    }
  }
  back_pass_.end_cycle();
  if (protocol::offence_side(mode_) != 0) {
    after_pause(world, time);
  } else if (catcher_ && !field::in_penalty_area(params_, world.player(*catcher_).side,
                                                 world.ball().pos)) {
    // The goalie carried the ball out of its area.
    call_catch_fault(world, world.player(*catcher_).side, time);
  } else {
    switch (mode_) {
      case PlayMode::GoalL:
      case PlayMode::GoalR:
        if (time - mode_since_ >= params_.after_goal_cycles) {
          change_mode(world, mode_ == PlayMode::GoalL ? PlayMode::KickOffR : PlayMode::KickOffL,
                      time);
        }
        break;
      case PlayMode::FirstHalfOver:
        if (time - mode_since_ >= params_.after_goal_cycles) {
          change_mode(world, PlayMode::KickOffR, time);
        }
        break;
      case PlayMode::DropBall:
        change_mode(world, PlayMode::PlayOn, time);
        break;
      case PlayMode::PlayOn:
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
              call(PlayMode::PlayOn, time);
              check_ball(world, time);
              break;
            }
          } else if (world.ball().vel.norm() > 0.0) {
            world.place_ball(world.ball().pos);
          }
          clear_opponents(world);
          if (params_.drop_ball_time > 0 && time - mode_since_ >= params_.drop_ball_time) {
            catcher_.reset();
            call(PlayMode::DropBall, time);
          }
        }
        break;
    }
  }
  prev_ball_ = world.ball().pos;
  have_prev_ball_ = true;
}

}  // namespace icp::sim
