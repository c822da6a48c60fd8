#include "icp/sim/game.hpp"

#include <algorithm>
#include <cmath>

#include "icp/sim/bot.hpp"
#include "icp/sim/player_actions.hpp"

namespace icp::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<SlotSpec> ordered(std::vector<SlotSpec> slots) {
  std::stable_sort(slots.begin(), slots.end(),
                   [](const SlotSpec& a, const SlotSpec& b) { return a.side < b.side; });
  return slots;
}

bool is_body(const PlayerCommand& c) {
  return std::holds_alternative<DashCmd>(c) || std::holds_alternative<TurnCmd>(c) ||
         std::holds_alternative<KickCmd>(c) || std::holds_alternative<MoveCmd>(c) ||
         std::holds_alternative<CatchCmd>(c) || std::holds_alternative<TackleCmd>(c);
}

}  // namespace

Game::Game(const ServerParams& params, Scenario scenario, std::uint64_t seed)
    : params_(params),
      scenario_(std::move(scenario)),
      world_(params_, seed),
      referee_(params_, scenario_.start_mode) {
  for (int t = 0; t < 2; ++t) {
    if (scenario_.team_names[t]) team_names_[t] = *scenario_.team_names[t];
  }
  for (const SlotSpec& spec : ordered(scenario_.slots)) {
    PlayerState p;
    p.side = spec.side;
    p.unum = spec.unum;
    p.goalie = spec.goalie;
    p.enabled = !spec.external;
    p.pos = spec.pos;
    p.vel = spec.vel;
    p.body = normalize_angle(spec.body);
    p.stamina = params_.stamina_max;
    p.effort = params_.effort_max;
    p.capacity = params_.stamina_capacity;
    p.flags = kStateStand | (spec.goalie ? kStateGoalie : 0u);
    world_.add_player(p);
    slots_.push_back({spec, false});
  }
  pending_.resize(slots_.size());
  world_.place_ball(scenario_.ball_pos, scenario_.ball_vel);
  auto_kick_off_ = scenario_.auto_kick_off;
  if (scenario_.start_mode != PlayMode::BeforeKickOff) {
    referee_.change_mode(world_, scenario_.start_mode, 0);
    // A scenario's start positions are authoritative: undo any restart setup.
    world_.place_ball(scenario_.ball_pos, scenario_.ball_vel);
    referee_.take_calls();
  }
}

std::optional<std::size_t> Game::claim(const std::string& team, bool goalie) {
  int t = -1;
  for (int k = 0; k < 2; ++k) {
    if (team_names_[k] == team) {
      t = k;
      break;
    }
  }
  if (t < 0) {
    for (int k = 0; k < 2; ++k) {
      if (team_names_[k].empty()) {
        t = k;
        break;
      }
    }
  }
  if (t < 0) return std::nullopt;
  const char side = t == 0 ? 'l' : 'r';
  std::optional<std::size_t> pick;
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const Slot& s = slots_[i];
    if (s.spec.side != side || !s.spec.external || s.claimed) continue;
    if (goalie && s.spec.goalie) {
      pick = i;
      break;
    }
    if (!pick) pick = i;
    if (!goalie) break;
  }
  if (!pick) return std::nullopt;
  team_names_[t] = team;
  slots_[*pick].claimed = true;
  PlayerState& p = world_.player(*pick);
  p.goalie = slots_[*pick].spec.goalie || goalie;
  p.flags = kStateStand | (p.goalie ? kStateGoalie : 0u);
  world_.set_enabled(*pick, true);
  world_.place_player(*pick, slots_[*pick].spec.pos, slots_[*pick].spec.vel);
  return pick;
}

std::optional<std::size_t> Game::reclaim(const std::string& team, int unum) {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    const char side = s.spec.side;
    if (team_name(side) != team || s.spec.unum != unum || !s.spec.external || s.claimed) continue;
    s.claimed = true;
    world_.set_enabled(i, true);
    return i;
  }
  return std::nullopt;
}

void Game::release(std::size_t player) {
  if (!slots_.at(player).claimed) return;
  slots_[player].claimed = false;
  world_.set_enabled(player, false);
  pending_[player] = Pending{};
}

std::size_t Game::external_slot_count() const {
  return static_cast<std::size_t>(
      std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.spec.external; }));
}

std::size_t Game::claimed_slot_count() const {
  return static_cast<std::size_t>(
      std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.claimed; }));
}

std::optional<std::size_t> Game::find_player(char side, int unum) const {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].spec.side == side && slots_[i].spec.unum == unum) return i;
  }
  return std::nullopt;
}

void Game::submit(std::size_t player, const PlayerCommand& command) {
  Pending& p = pending_.at(player);
  if (is_body(command)) {
    if (!p.body) p.body = command;
  } else if (const auto* n = std::get_if<TurnNeckCmd>(&command)) {
    if (!p.neck) p.neck = n->moment;
  } else if (const auto* v = std::get_if<ChangeViewCmd>(&command)) {
    p.view = *v;
  } else if (const auto* s = std::get_if<SayCmd>(&command)) {
    p.say.push_back(s->message);
  }
}

void Game::trainer_move_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel) {
  world_.place_ball(pos, vel);
}

bool Game::trainer_move_player(char side, int unum, const Eigen::Vector2d& pos,
                               std::optional<double> body, std::optional<Eigen::Vector2d> vel) {
  const auto i = find_player(side, unum);
  if (!i) return false;
  world_.place_player(*i, pos, vel);
  if (body) world_.player(*i).body = normalize_angle(*body);
  return true;
}

void Game::trainer_change_mode(PlayMode mode) { referee_.change_mode(world_, mode, time_); }

void Game::trainer_start() {
  if (referee_.mode() == PlayMode::BeforeKickOff) {
    referee_.change_mode(world_, PlayMode::KickOffL, time_);
  }
}

void Game::trainer_recover() {
  for (std::size_t i = 0; i < world_.player_count(); ++i) {
    PlayerState& p = world_.player(i);
    p.stamina = params_.stamina_max;
    p.effort = params_.effort_max;
    p.recovery = 1.0;
    p.capacity = params_.stamina_capacity;
  }
}

void Game::execute(std::size_t i, Pending& pending) {
  PlayerState& p = world_.player(i);
  if (!p.enabled) return;
  // A tackler is frozen for tackle_cycles: its body commands are ignored.
  if (pending.body && p.tackle_cycles == 0) {
    const PlayerCommand& c = *pending.body;
    if (const auto* d = std::get_if<DashCmd>(&c)) {
      world_.push_player(i, dash_acceleration(params_, p, d->power, d->dir));
      ++p.counts.dash;
    } else if (const auto* t = std::get_if<TurnCmd>(&c)) {
      p.body = normalize_angle(p.body + turn_angle(params_, p, t->moment, &world_.rng()));
      ++p.counts.turn;
    } else if (const auto* k = std::get_if<KickCmd>(&c)) {
      if (referee_.may_kick(world_, i) && is_kickable(params_, p, world_.ball())) {
        world_.push_ball(
            i, kick_acceleration(params_, p, world_.ball(), k->power, k->dir, &world_.rng()));
        p.flags |= kStateKick;
        ++p.counts.kick;
        kick_history_.push_back({time_, p.side, p.unum});
        referee_.on_kick(world_, i, time_);
      } else {
        p.flags |= kStateKickFault;
      }
    } else if (const auto* m = std::get_if<MoveCmd>(&c)) {
      if (referee_.may_move(world_, i)) {
        const Eigen::Vector2d to(m->x * p.side_sign(), m->y * p.side_sign());
        world_.place_player(i, to, Eigen::Vector2d{0.0, 0.0});
        if (referee_.ball_catcher() && *referee_.ball_catcher() == i) ++p.goalie_moves;
        ++p.counts.move;
      }
    } else if (const auto* tk = std::get_if<TackleCmd>(&c)) {
      p.tackle_cycles = params_.tackle_cycles;
      ++p.counts.tackle;
      const BallState& b = world_.ball();
      const double fail = tackle_fail_probability(params_, p, b);
      // The draw is part of the rules (like catch_probability): with noise
      // off a tackle succeeds when its success probability is at least 1/2.
      const bool success =
          fail < 1.0 && (params_.noise ? world_.rng().uniform(0.0, 1.0) < 1.0 - fail : fail <= 0.5);
      if (success && referee_.may_kick(world_, i)) {
        p.flags |= kStateTackle;
        world_.push_ball(
            i, tackle_acceleration(params_, p, b, tk->power_or_angle, fail, &world_.rng()));
        kick_history_.push_back({time_, p.side, p.unum});
        referee_.on_kick(world_, i, time_);
        if (tk->foul) p.tackle_cycles = 0;
      } else {
        p.flags |= kStateTackle | kStateTackleFault;
      }
    } else if (const auto* ca = std::get_if<CatchCmd>(&c)) {
      const BallState& b = world_.ball();
      const double own_x = -p.side_sign() * params_.half_length();
      const bool in_area = std::fabs(b.pos.x() - own_x) <= params_.penalty_area_length &&
                           std::fabs(b.pos.y()) <= params_.penalty_area_width / 2.0;
      bool caught = false;
      if (p.goalie && p.catch_ban == 0 && referee_.mode() == PlayMode::PlayOn && in_area &&
          in_catch_area(params_, p, b, ca->dir)) {
        const double roll = params_.noise ? world_.rng().uniform(0.0, 1.0) : 0.0;
        caught = roll < params_.catch_probability;
      }
      if (caught) {
        p.catch_ban = params_.catch_ban_cycle;
        p.flags |= kStateCatch;
        const Eigen::Vector2d rel = b.pos - p.pos;
        p.body = normalize_angle(std::atan2(rel.y(), rel.x()) * 180.0 / kPi);
        world_.push_ball(i, Eigen::Vector2d::Zero());
        referee_.on_catch(world_, i, time_);
        ++p.counts.catch_;
      } else {
        p.flags |= kStateCatchFault;
      }
    }
  }
  if (pending.neck) {
    const double m = std::clamp(*pending.neck, params_.min_neck_moment, params_.max_neck_moment);
    p.neck = std::clamp(p.neck + m, params_.min_neck_ang, params_.max_neck_ang);
    ++p.counts.turn_neck;
  }
  if (pending.view) {
    p.view_width = pending.view->width == "narrow" ? 0 : pending.view->width == "wide" ? 2 : 1;
    if (!pending.view->quality.empty()) p.high_quality = pending.view->quality == "high";
    ++p.counts.change_view;
  }
  for (std::string& msg : pending.say) {
    if (msg.size() > static_cast<std::size_t>(params_.say_msg_size)) continue;
    said_.push_back({i, std::move(msg)});
    ++p.counts.say;
  }
  pending = Pending{};
}

void Game::step() {
  if (outcome_) return;
  said_.clear();
  // Bots decide on the state every client saw.
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (slots_[i].spec.external || !world_.player(i).enabled) continue;
    if (pending_[i].body) continue;
    if (auto c = bot_command(slots_[i].spec.bot, world_, i, referee_.mode(),
                             referee_.may_kick(world_, i))) {
      pending_[i].body = *c;
    }
  }
  for (std::size_t i = 0; i < world_.player_count(); ++i) {
    PlayerState& p = world_.player(i);
    p.flags = kStateStand | (p.goalie ? kStateGoalie : 0u);
    if (!p.enabled) p.flags = kStateDisable;
  }
  for (std::size_t i = 0; i < slots_.size(); ++i) execute(i, pending_[i]);

  world_.step();
  for (std::size_t i = 0; i < world_.player_count(); ++i) {
    PlayerState& p = world_.player(i);
    if (!p.enabled) continue;
    if (p.catch_ban > 0) --p.catch_ban;
    if (p.tackle_cycles > 0) --p.tackle_cycles;
    update_stamina(params_, p);
  }
  ++time_;
  if (auto_kick_off_ > 0 && time_ >= auto_kick_off_ && referee_.mode() == PlayMode::BeforeKickOff) {
    referee_.change_mode(world_, PlayMode::KickOffL, time_);
  }
  referee_.judge(world_, time_);

  for (std::size_t i = 0; i < world_.player_count(); ++i) {
    const PlayerState& p = world_.player(i);
    if (p.enabled && ((p.flags & kStateKick) != 0 || is_kickable(params_, p, world_.ball()))) {
      had_ball_.insert({p.side, p.unum});
    }
  }
  std::vector<RefereeCall> calls = referee_.take_calls();
  check_end(calls);
  calls_.insert(calls_.end(), calls.begin(), calls.end());
  call_history_.insert(call_history_.end(), calls.begin(), calls.end());
}

std::vector<RefereeCall> Game::take_calls() {
  std::vector<RefereeCall> out;
  out.swap(calls_);
  return out;
}

void Game::end(const std::string& name) {
  if (!outcome_) outcome_ = Outcome{name, time_};
}

bool Game::condition_met(const EndCondition& c, const std::vector<RefereeCall>& calls) const {
  if (time_ < c.min_cycle) return false;
  if (c.after_touch_by && had_ball_.count({c.after_touch_by->side, c.after_touch_by->unum}) == 0) {
    return false;
  }
  const BallState& ball = world_.ball();
  switch (c.kind) {
    case EndCondition::Kind::Goal:
      return std::any_of(calls.begin(), calls.end(), [](const RefereeCall& r) {
        return r.mode == PlayMode::GoalL || r.mode == PlayMode::GoalR;
      });
    case EndCondition::Kind::Controlled: {
      const auto i = find_player(c.player.side, c.player.unum);
      if (!i) return false;
      const PlayerState& p = world_.player(*i);
      return p.enabled && is_kickable(params_, p, ball) && c.region.contains(ball.pos);
    }
    case EndCondition::Kind::Intercepted:
      for (const PlayerState& p : world_.players()) {
        if (p.enabled && p.side == c.team && is_kickable(params_, p, ball)) return true;
      }
      return false;
    case EndCondition::Kind::PlayModeIs:
      return std::find(c.modes.begin(), c.modes.end(), referee_.mode()) != c.modes.end();
  }
  return false;
}

void Game::check_end(const std::vector<RefereeCall>& calls) {
  for (const EndCondition& c : scenario_.end) {
    if (!condition_met(c, calls)) continue;
    if (c.kind == EndCondition::Kind::Goal && c.outcome.empty()) {
      end(referee_.mode() == PlayMode::GoalL ? "goal_l" : "goal_r");
    } else {
      end(c.outcome);
    }
    return;
  }
  if (referee_.mode() == PlayMode::TimeOver) {
    end("time_over");
    return;
  }
  if (scenario_.cycle_limit > 0 && time_ >= scenario_.cycle_limit) end("cycle_limit");
}

}  // namespace icp::sim
