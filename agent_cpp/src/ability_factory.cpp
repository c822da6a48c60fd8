#include "icp/agent/ability_factory.hpp"

#include <cstring>
#include <string_view>

#include "icp/agent/abilities/ball_sender.hpp"
#include "icp/agent/abilities/coarse.hpp"
#include "icp/agent/abilities/fine.hpp"
#include "icp/agent/abilities/medium.hpp"

namespace icp::agent {
namespace {

using bb::Param;

struct Args {
  const bb::Command& c;
  std::size_t size() const { return c.num_params; }
  bool is_number(std::size_t i) const {
    return i < c.num_params &&
           (c.params[i].kind == Param::kInt || c.params[i].kind == Param::kFloat);
  }
  bool is_point(std::size_t i) const {
    return i < c.num_params && c.params[i].kind == Param::kPoint;
  }
  bool is_atom(std::size_t i) const { return i < c.num_params && c.params[i].kind == Param::kAtom; }
  double num(std::size_t i) const { return c.params[i].x; }
  Vec2 point(std::size_t i) const { return {c.params[i].x, c.params[i].y}; }
  std::string atom(std::size_t i) const {
    return std::string(c.params[i].atom, strnlen(c.params[i].atom, sizeof c.params[i].atom));
  }
};

std::unique_ptr<Ability> build(std::string_view name, const Args& a, std::string& reason) {
  reason = "bad_params";
  const std::size_t n = a.size();
  if (name == "kick") {
    if (n == 2 && a.is_number(0) && a.is_number(1))
      return std::make_unique<Kick>(a.num(0), a.num(1));
  } else if (name == "dash") {
    if (n == 1 && a.is_number(0)) return std::make_unique<Dash>(a.num(0));
  } else if (name == "turn") {
    if (n == 1 && a.is_number(0)) return std::make_unique<Turn>(a.num(0));
  } else if (name == "move") {
    if (n == 2 && a.is_number(0) && a.is_number(1))
      return std::make_unique<Move>(a.num(0), a.num(1));
    if (n == 1 && a.is_point(0)) return std::make_unique<Move>(a.point(0).x(), a.point(0).y());
  } else if (name == "turnToPoint") {
    if (n == 1 && a.is_point(0)) return std::make_unique<TurnToPoint>(a.point(0));
  } else if (name == "dashToPoint") {
    if (n == 1 && a.is_point(0)) return std::make_unique<DashToPoint>(a.point(0));
  } else if (name == "kickToPoint") {
    if (n == 2 && a.is_point(0) && a.is_number(1) && a.num(1) >= 0)
      return std::make_unique<KickToPoint>(a.point(0), a.num(1));
  } else if (name == "intercept") {
    if (n == 0) return std::make_unique<Intercept>();
  } else if (name == "moveToPos") {
    if (n == 1 && a.is_point(0)) return std::make_unique<MoveToPos>(a.point(0), 1.0);
    if (n == 2 && a.is_point(0) && a.is_number(1) && a.num(1) > 0)
      return std::make_unique<MoveToPos>(a.point(0), a.num(1));
  } else if (name == "dribble") {
    if (n == 1 && a.is_point(0)) return std::make_unique<Dribble>(a.point(0));
  } else if (name == "directPass") {
    if (n >= 1 && n <= 2 && a.is_number(0)) {
      const double speed = n == 2 && a.is_atom(1)     ? DirectPass::end_speed_of(a.atom(1))
                           : n == 2 && a.is_number(1) ? a.num(1)
                                                      : DirectPass::end_speed_of("normal");
      if (speed >= 0) return std::make_unique<DirectPass>(static_cast<int>(a.num(0)), speed);
    }
  } else if (name == "kickTo") {
    if (n == 2 && a.is_point(0) && a.is_number(1) && a.num(1) >= 0)
      return std::make_unique<KickTo>(a.point(0), a.num(1));
    if (n == 1 && a.is_point(0)) return std::make_unique<KickTo>(a.point(0), 0.0);
  } else if (name == "receivePass") {
    if (n == 0) return std::make_unique<ReceivePass>();
  } else if (name == "goalShot") {
    if (n == 0) return std::make_unique<GoalShot>();
  } else if (name == "holdBall") {
    if (n == 0) return std::make_unique<HoldBall>(1);
    if (n == 1 && a.is_number(0) && a.num(0) >= 1)
      return std::make_unique<HoldBall>(static_cast<int>(a.num(0)));
    if (n == 2 && a.is_number(0) && a.num(0) >= 1 && a.is_point(1))
      return std::make_unique<HoldBall>(static_cast<int>(a.num(0)), a.point(1));
  } else if (name == "stop") {
    if (n == 0) return std::make_unique<Stop>();
  } else {
    reason = "unknown_ability";
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<Ability> make_ability(const bb::Command& command, std::string& reason) {
  const std::string_view name(command.ability, strnlen(command.ability, sizeof command.ability));
  auto ability = build(name, Args{command}, reason);
  if (ability) reason.clear();
  return ability;
}

}  // namespace icp::agent
