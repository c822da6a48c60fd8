#include "icp/agent/world_model.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace icp::agent {

std::string own_playmode(const std::string& name, char side) {
  const char own = side;
  auto sided = [&](char c) { return c == own ? std::string("own") : std::string("opp"); };
  // goal_l_3 (referee message) -> goal_own / goal_opp
  if (name.size() >= 6 && name.compare(0, 5, "goal_") == 0 && (name[5] == 'l' || name[5] == 'r') &&
      (name.size() == 6 || name[6] == '_'))
    return "goal_" + sided(name[5]);
  const auto n = name.size();
  if (n >= 2 && name[n - 2] == '_' && (name[n - 1] == 'l' || name[n - 1] == 'r'))
    return name.substr(0, n - 1) + sided(name[n - 1]);
  return name;
}

WorldModel::WorldModel(protocol::ServerParams params) : params_(params) {}

void WorldModel::set_identity(char side, int unum) {
  side_ = side;
  unum_ = unum;
}

bool WorldModel::is_kickable(const PlayerState& p, const Vec2& ball) const {
  return (ball - p.pos).norm() <= params_.kickable_distance();
}

std::vector<WorldEvent> WorldModel::update(const protocol::FullState& fs) {
  std::vector<WorldEvent> events;
  const BallState prev_ball = ball_;
  const std::vector<PlayerState> prev_players = players_;
  const std::string prev_mode = playmode_;
  const int prev_cycle = cycle_;

  cycle_ = fs.time;
  playmode_ = own_playmode(fs.play_mode, side_);
  score_own_ = fs.score_own;
  score_opp_ = fs.score_opp;

  BallState obs;
  obs.pos = to_own(fs.ball_pos);
  obs.vel = to_own(fs.ball_vel);
  obs.valid = true;

  players_.clear();
  for (const auto& fp : fs.players) {
    PlayerState p;
    p.unum = fp.unum;
    p.own_team = fp.side == side_;
    p.goalie = fp.goalie;
    p.pos = to_own(fp.pos);
    p.vel = to_own(fp.vel);
    p.body = to_own_dir(fp.body);
    p.neck = fp.neck;
    p.stamina = fp.stamina;
    p.effort = fp.effort;
    p.kicked = fp.kicked;
    players_.push_back(p);
  }

  // Who kicked: the `k` flag, else a velocity change nobody but a kick explains.
  PlayerId kicker = 0;
  // In 64 bits: a time of INT_MAX (a clamped one) must not overflow.
  const bool consecutive = prev_ball.valid && prev_cycle >= 0 &&
                           std::int64_t{cycle_} == std::int64_t{prev_cycle} + 1;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : players_) {
    if (p.kicked && (obs.pos - p.pos).norm() < best) {
      best = (obs.pos - p.pos).norm();
      kicker = p.id();
    }
  }
  if (kicker == 0 && consecutive) {
    const Vec2 expected_vel = prev_ball.vel * params_.ball_decay;
    const Vec2 expected_pos = prev_ball.pos + prev_ball.vel;
    if ((obs.vel - expected_vel).norm() > 0.02 && (obs.pos - expected_pos).norm() < 4.0) {
      for (const auto& p : prev_players) {
        if (p.kickable && (prev_ball.pos - p.pos).norm() < best) {
          best = (prev_ball.pos - p.pos).norm();
          kicker = p.id();
        }
      }
    }
  }

  if (kicker == 0 && consecutive && filter_alpha_ < 1.0) {
    const double a = filter_alpha_;
    obs.pos = a * obs.pos + (1 - a) * (prev_ball.pos + prev_ball.vel);
    obs.vel = a * obs.vel + (1 - a) * (prev_ball.vel * params_.ball_decay);
  }
  ball_ = obs;
  for (auto& p : players_) p.kickable = is_kickable(p, ball_.pos);

  if (!prev_mode.empty() && playmode_ != prev_mode) {
    WorldEvent e;
    e.kind = WorldEvent::kPlaymode;
    e.playmode = playmode_;
    events.push_back(e);
    pass_from_ = 0;
  } else if (prev_mode.empty() && !playmode_.empty()) {
    WorldEvent e;
    e.kind = WorldEvent::kPlaymode;
    e.playmode = playmode_;
    events.push_back(e);
  }
  if (kicker != 0) {
    last_kicker_ = kicker;
    pass_from_ = kicker > 0 ? kicker : 0;
    WorldEvent e;
    e.kind = WorldEvent::kBallKicked;
    e.player = kicker;
    events.push_back(e);
  } else if (pass_from_ != 0) {
    for (const auto& p : players_) {
      if (!p.kickable) continue;
      if (!p.own_team) {
        pass_from_ = 0;  // intercepted
        break;
      }
      if (p.unum != pass_from_) {
        WorldEvent e;
        e.kind = WorldEvent::kPassReceived;
        e.player = p.unum;
        events.push_back(e);
        pass_from_ = 0;
        break;
      }
    }
  }
  return events;
}

const PlayerState* WorldModel::self() const {
  for (const auto& p : players_)
    if (p.own_team && p.unum == unum_) return &p;
  return nullptr;
}

const PlayerState* WorldModel::find(PlayerId id) const {
  for (const auto& p : players_)
    if (p.id() == id) return &p;
  return nullptr;
}

const PlayerState* WorldModel::ball_owner() const {
  const PlayerState* best = nullptr;
  for (const auto& p : players_)
    if (p.kickable &&
        (best == nullptr || (p.pos - ball_.pos).norm() < (best->pos - ball_.pos).norm()))
      best = &p;
  return best;
}

Vec2 WorldModel::ball_pos_in(int k) const {
  const double d = params_.ball_decay;
  return ball_.pos + ball_.vel * (1.0 - std::pow(d, k)) / (1.0 - d);
}

Vec2 WorldModel::ball_vel_in(int k) const { return ball_.vel * std::pow(params_.ball_decay, k); }

Vec2 WorldModel::player_pos_in(const PlayerState& p, int k) const {
  const double d = params_.player_decay;
  return p.pos + p.vel * (1.0 - std::pow(d, k)) / (1.0 - d);
}

bb::WorldSnapshot WorldModel::snapshot() const {
  bb::WorldSnapshot w;
  w.cycle = cycle_;
  w.side = side_ == 'l' ? 1 : -1;
  w.unum = unum_;
  w.score_own = score_own_;
  w.score_opp = score_opp_;
  std::snprintf(w.playmode, sizeof w.playmode, "%s", playmode_.c_str());
  w.ball_valid = ball_.valid ? 1 : 0;
  w.ball_x = ball_.pos.x();
  w.ball_y = ball_.pos.y();
  w.ball_vx = ball_.vel.x();
  w.ball_vy = ball_.vel.y();
  w.params = bb::model_params(params_);
  w.last_kicker = last_kicker_;
  const PlayerState* owner = ball_owner();
  int n = 0;
  for (const auto& p : players_) {
    if (n >= static_cast<int>(bb::kMaxPlayers)) break;
    auto& s = w.players[n];
    s.x = p.pos.x();
    s.y = p.pos.y();
    s.vx = p.vel.x();
    s.vy = p.vel.y();
    s.body = p.body;
    s.neck = p.neck;
    s.stamina = p.stamina;
    s.effort = p.effort;
    s.unum = p.unum;
    s.own_team = p.own_team ? 1 : 0;
    s.goalie = p.goalie ? 1 : 0;
    s.kickable = p.kickable ? 1 : 0;
    s.ball_owner = owner == &p ? 1 : 0;
    s.kicked = p.kicked ? 1 : 0;
    if (p.own_team && p.unum == unum_) w.self_index = n;
    ++n;
  }
  w.num_players = n;
  return w;
}

}  // namespace icp::agent
