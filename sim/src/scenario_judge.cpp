#include "icp/sim/scenario_judge.hpp"

#include <vector>

namespace icp::sim {

ScenarioJudge::ScenarioJudge(const Scenario& scenario, std::string left, std::string right,
                             double kickable_distance)
    : scenario_(scenario), names_{std::move(left), std::move(right)}, kickable_(kickable_distance) {}

void ScenarioJudge::heard(const std::string& message) {
  if (message.rfind("goal_l_", 0) == 0) goal_ = 'l';
  if (message.rfind("goal_r_", 0) == 0) goal_ = 'r';
  if (const auto mode = protocol::parse_play_mode(message)) mode_ = *mode;
}

std::optional<std::string> ScenarioJudge::seen(const protocol::LookReply& look, int cycle) {
  // Who can kick the ball now (a player within the kickable distance).
  std::vector<std::pair<char, int>> kickers;
  for (const protocol::LookPlayer& p : look.players) {
    const char side = p.team == names_[0] ? 'l' : p.team == names_[1] ? 'r' : 0;
    if (side == 0 || (p.pos - look.ball_pos).norm() > kickable_) continue;
    kickers.emplace_back(side, p.unum);
    touched_[{side, p.unum}] = true;
  }
  const auto has_ball = [&](char side, int unum) {
    for (const auto& k : kickers) {
      if (k.first == side && (unum == 0 || k.second == unum)) return true;
    }
    return false;
  };
  for (const EndCondition& c : scenario_.end) {
    if (cycle < c.min_cycle) continue;
    if (c.after_touch_by && !touched_[{c.after_touch_by->side, c.after_touch_by->unum}]) continue;
    switch (c.kind) {
      case EndCondition::Kind::Goal:
        if (goal_) return c.outcome.empty() ? std::string("goal_") + *goal_ : c.outcome;
        break;
      case EndCondition::Kind::Controlled:
        if (has_ball(c.player.side, c.player.unum) && c.region.contains(look.ball_pos)) {
          return c.outcome.empty() ? "controlled" : c.outcome;
        }
        break;
      case EndCondition::Kind::Intercepted:
        if (has_ball(c.team, 0)) return c.outcome.empty() ? "intercepted" : c.outcome;
        break;
      case EndCondition::Kind::PlayModeIs:
        for (const protocol::PlayMode m : c.modes) {
          if (mode_ == m) return c.outcome.empty() ? "play_mode" : c.outcome;
        }
        break;
    }
  }
  if (scenario_.cycle_limit > 0 && cycle >= scenario_.cycle_limit) return "cycle_limit";
  return std::nullopt;
}

}  // namespace icp::sim
