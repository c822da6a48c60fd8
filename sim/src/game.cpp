#include "icp/sim/game.hpp"

#include <algorithm>
#include <cmath>

#include "icp/protocol/overloaded.hpp"
#include "icp/sim/bot.hpp"
#include "icp/sim/player_actions.hpp"
#include "icp/sim/world_check.hpp"

namespace icp::sim {
namespace {

std::vector<SlotSpec> ordered(std::vector<SlotSpec> slots) {
  std::stable_sort(slots.begin(), slots.end(),
                   [](const SlotSpec& a, const SlotSpec& b) { return a.side < b.side; });
  return slots;
}

}  // namespace

Game::Game(const protocol::ServerParams& params, Scenario scenario, std::uint64_t seed)
    : params_(params),
      scenario_(std::move(scenario)),
      world_(params_, seed),
      referee_(params_, scenario_.start_mode, seed) {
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
  if (scenario_.start_mode != protocol::PlayMode::BeforeKickOff) {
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

void Game::submit(std::size_t player, const protocol::PlayerCommand& command) {
  Pending& p = pending_.at(player);
  const auto body = [&p](const BodyCommand& c) {
    if (!p.body) p.body = c;
  };
  std::visit(protocol::Overloaded{
                 [&](const protocol::DashCmd& c) { body(c); },
                 [&](const protocol::TurnCmd& c) { body(c); },
                 [&](const protocol::KickCmd& c) { body(c); },
                 [&](const protocol::MoveCmd& c) { body(c); },
                 [&](const protocol::CatchCmd& c) { body(c); },
                 [&](const protocol::TackleCmd& c) { body(c); },
                 [&](const protocol::TurnNeckCmd& c) {
                   if (!p.neck) p.neck = c.moment;
                 },
                 [&](const protocol::ChangeViewCmd& c) { p.view = c; },
                 [&](const protocol::ChangeFocusCmd& c) { p.focus.push_back(c); },
                 [&](const protocol::SayCmd& c) { p.say.push_back(c.message); },
                 // The connection's commands: the server answers them itself.
                 [](const protocol::InitCmd&) {},
                 [](const protocol::ReconnectCmd&) {},
                 [](const protocol::ByeCmd&) {},
                 [](const protocol::DoneCmd&) {},
                 [](const protocol::SenseBodyCmd&) {},
                 [](const protocol::ScoreCmd&) {},
                 [](const protocol::IgnoredCmd&) {},
             },
             command);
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

void Game::trainer_change_mode(protocol::PlayMode mode) {
  referee_.change_mode(world_, mode, time_);
}

void Game::trainer_start() {
  if (referee_.mode() == protocol::PlayMode::BeforeKickOff) {
    referee_.change_mode(world_, protocol::PlayMode::KickOffL, time_);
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

void Game::execute(std::size_t i, Pending& pending, const std::vector<bool>& dashed) {
  PlayerState& p = world_.player(i);
  if (!p.enabled) return;
  // A tackler is frozen for tackle_cycles: its body commands are ignored.
  if (pending.body && p.tackle_cycles == 0 && p.foul_cycles == 0) {
    std::visit(
        protocol::Overloaded{
            [&](const protocol::DashCmd& d) {
              world_.push_player(i, dash_acceleration(params_, p, d.power, d.dir));
              ++p.counts.dash;
            },
            [&](const protocol::TurnCmd& t) {
              p.body = normalize_angle(p.body + turn_angle(params_, p, t.moment, &world_.rng()));
              ++p.counts.turn;
            },
            [&](const protocol::KickCmd& k) {
              const bool allowed = referee_.may_kick(world_, i);
              if (allowed && is_kickable(params_, p, world_.ball())) {
                const Eigen::Vector2d a =
                    kick_acceleration(params_, p, world_.ball(), k.power, k.dir, &world_.rng());
                world_.push_ball(i, a);
                p.flags |= kStateKick;
                ++p.counts.kick;
                kick_history_.push_back({time_, p.side, p.unum});
                referee_.on_kick(world_, i, time_, a.norm());
              } else {
                p.flags |= kStateKickFault;
                if (allowed) referee_.on_failed_kick(world_, i, time_);
              }
            },
            [&](const protocol::MoveCmd& m) {
              if (referee_.may_move(world_, i)) {
                const Eigen::Vector2d to(m.x * p.side_sign(), m.y * p.side_sign());
                world_.place_player(i, to, Eigen::Vector2d{0.0, 0.0});
                if (referee_.ball_catcher() && *referee_.ball_catcher() == i) ++p.goalie_moves;
                ++p.counts.move;
              }
            },
            [&](const protocol::TackleCmd& tk) {
              p.tackle_cycles = params_.tackle_cycles;
              ++p.counts.tackle;
              const BallState& b = world_.ball();
              // rcssserver: `on` is a foul only with an opponent on the ball,
              // and such a tackle succeeds more easily (foul_exponent).
              bool foul = false;
              for (const PlayerState& o : world_.players()) {
                if (tk.foul && o.enabled && o.side != p.side && is_kickable(params_, o, b)) foul = true;
              }
              protocol::ServerParams tp = params_;
              if (foul) tp.tackle_exponent = params_.foul_exponent;
              const double fail = tackle_fail_probability(tp, p, b);
              // The draw is part of the rules (like catch_probability): with noise
              // off a tackle succeeds when its success probability is at least 1/2.
              const bool success =
                  fail < 1.0 &&
                  (params_.noise ? world_.rng().uniform(0.0, 1.0) < 1.0 - fail : fail <= 0.5);
              if (success && referee_.may_kick(world_, i)) {
                p.flags |= kStateTackle;
                const Eigen::Vector2d a =
                    tackle_acceleration(params_, p, b, tk.power_or_angle, fail, &world_.rng());
                world_.push_ball(i, a);
                kick_history_.push_back({time_, p.side, p.unum});
                if (foul) p.tackle_cycles = 0;
                referee_.on_tackle(world_, i, time_, a.norm(), foul, dashed);
              } else {
                p.flags |= kStateTackle | kStateTackleFault;
                referee_.on_failed_kick(world_, i, time_);
              }
            },
            [&](const protocol::CatchCmd& ca) {
              const BallState& b = world_.ball();
              bool caught = false;
              // rcssserver: every catch a goalie may try in play_on bans the
              // next for catch_ban_cycle, caught or not; a catch outside the
              // penalty area is made and judged a catch fault by the referee.
              if (p.goalie && p.catch_ban == 0 && referee_.mode() == protocol::PlayMode::PlayOn) {
                p.catch_ban = params_.catch_ban_cycle;
                if (in_catch_area(params_, p, b, ca.dir)) {
                  const double roll = params_.noise ? world_.rng().uniform(0.0, 1.0) : 0.0;
                  caught = roll < params_.catch_probability;
                }
              }
              if (caught) {
                p.flags |= kStateCatch;
                const Eigen::Vector2d rel = b.pos - p.pos;
                p.body = normalize_angle(protocol::rad2deg(std::atan2(rel.y(), rel.x())));
                world_.push_ball(i, Eigen::Vector2d::Zero());
                referee_.on_catch(world_, i, time_);
                ++p.counts.catch_;
              } else {
                p.flags |= kStateCatchFault;
              }
            }},
        *pending.body);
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
  // rcssserver's Player::change_focus: not a body command, every one counts;
  // the point stays within 40 m and the view cone.
  for (const protocol::ChangeFocusCmd& f : pending.focus) {
    const double half_cone = p.view_width == 0 ? 22.5 : p.view_width == 2 ? 90.0 : 45.0;
    p.focus_dist = std::clamp(p.focus_dist + f.dist, 0.0, 40.0);
    p.focus_dir = std::clamp(normalize_angle(p.focus_dir + f.dir), -half_cone, half_cone);
    ++p.counts.change_focus;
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
      submit(i, *c);
    }
  }
  // Who dashes this cycle (a foul needs the fouled player to have dashed).
  std::vector<bool> dashed(world_.player_count(), false);
  for (std::size_t i = 0; i < world_.player_count(); ++i) {
    PlayerState& p = world_.player(i);
    p.flags = kStateStand | (p.goalie ? kStateGoalie : 0u) | p.card_flags();
    if (p.foul_cycles > 0) p.flags |= kStateFoulCharged;
    if (!p.enabled) p.flags = kStateDisable | p.card_flags();
    dashed[i] = p.enabled && p.tackle_cycles == 0 && p.foul_cycles == 0 && pending_[i].body &&
                std::holds_alternative<protocol::DashCmd>(*pending_[i].body);
  }
  for (std::size_t i = 0; i < slots_.size(); ++i) execute(i, pending_[i], dashed);

  world_.step();
  referee_.on_touches(world_, time_);
  for (std::size_t i = 0; i < world_.player_count(); ++i) {
    PlayerState& p = world_.player(i);
    if (!p.enabled) continue;
    if (p.catch_ban > 0) --p.catch_ban;
    if (p.tackle_cycles > 0) --p.tackle_cycles;
    if (p.foul_cycles > 0) --p.foul_cycles;
    update_stamina(params_, p);
  }
  ++time_;
  if (auto bad = non_finite_state(world_)) {
    failure_ = std::move(*bad);
    end("non_finite");
    return;
  }
  if (auto_kick_off_ > 0 && time_ >= auto_kick_off_ &&
      referee_.mode() == protocol::PlayMode::BeforeKickOff) {
    referee_.change_mode(world_, protocol::PlayMode::KickOffL, time_);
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
        return r.mode == protocol::PlayMode::GoalL || r.mode == protocol::PlayMode::GoalR;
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
      end(referee_.mode() == protocol::PlayMode::GoalL ? "goal_l" : "goal_r");
    } else {
      end(c.outcome);
    }
    return;
  }
  if (referee_.mode() == protocol::PlayMode::TimeOver) {
    end("time_over");
    return;
  }
  if (scenario_.cycle_limit > 0 && time_ >= scenario_.cycle_limit) end("cycle_limit");
}

}  // namespace icp::sim
