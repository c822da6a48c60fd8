#include "icp/agent/ability_table.hpp"

#include <algorithm>
#include <cstring>

#include "icp/agent/abilities/ball_sender.hpp"
#include "icp/agent/abilities/coarse.hpp"
#include "icp/agent/abilities/fine.hpp"
#include "icp/agent/abilities/medium.hpp"
#include "icp/agent/abilities/strategic.hpp"

namespace icp::agent {

using bb::Param;
using bb::ParamType;

std::string CommandArgs::atom(std::size_t i) const {
  return std::string(c_.params[i].atom, strnlen(c_.params[i].atom, sizeof c_.params[i].atom));
}

ParamType CommandArgs::type(std::size_t i) const {
  if (i >= c_.num_params) return ParamType::kNone;
  switch (c_.params[i].kind) {
    case Param::kInt:
    case Param::kFloat:
      return ParamType::kNumber;
    case Param::kPoint:
      return ParamType::kPoint;
    case Param::kAtom:
      return ParamType::kAtom;
    default:
      return ParamType::kNone;
  }
}

namespace {

constexpr ParamType N = ParamType::kNumber;
constexpr ParamType P = ParamType::kPoint;
constexpr ParamType A = ParamType::kAtom;

using Ptr = std::unique_ptr<Ability>;

const std::vector<AbilityEntry>& table() {
  static const std::vector<AbilityEntry> rows = {
      {"kick",
       {N, N},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<Kick>(a.num(0), a.num(1)); }},
      {"dash",
       {N},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<Dash>(a.num(0)); }},
      {"turn",
       {N},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<Turn>(a.num(0)); }},
      {"move",
       {N, N},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<Move>(a.num(0), a.num(1)); }},
      {"move",
       {P},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return std::make_unique<Move>(a.point(0).x(), a.point(0).y());
       }},
      {"turnToPoint",
       {P},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<TurnToPoint>(a.point(0)); }},
      {"dashToPoint",
       {P},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<DashToPoint>(a.point(0)); }},
      {"kickToPoint",
       {P, N},
       "sent",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return a.num(1) >= 0 ? std::make_unique<KickToPoint>(a.point(0), a.num(1)) : nullptr;
       }},
      {"intercept",
       {},
       "ball_kickable",
       [](const CommandArgs&, const AbilityContext&) -> Ptr { return std::make_unique<Intercept>(); }},
      {"moveToPos",
       {P},
       "at_target",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<MoveToPos>(a.point(0), 1.0); }},
      {"moveToPos",
       {P, N},
       "at_target",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return a.num(1) > 0 ? std::make_unique<MoveToPos>(a.point(0), a.num(1)) : nullptr;
       }},
      {"dribble",
       {P},
       "at_target_with_ball",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<Dribble>(a.point(0)); }},
      {"directPass",
       {N},
       "ball_away",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return std::make_unique<DirectPass>(static_cast<int>(a.num(0)),
                                             DirectPass::end_speed_of("normal"));
       }},
      {"directPass",
       {N, A},
       "ball_away",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         const double speed = DirectPass::end_speed_of(a.atom(1));
         return speed >= 0 ? std::make_unique<DirectPass>(static_cast<int>(a.num(0)), speed)
                           : nullptr;
       }},
      {"directPass",
       {N, N},
       "ball_away",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return a.num(1) >= 0 ? std::make_unique<DirectPass>(static_cast<int>(a.num(0)), a.num(1))
                              : nullptr;
       }},
      {"kickTo",
       {P, N},
       "ball_away",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return a.num(1) >= 0 ? std::make_unique<KickTo>(a.point(0), a.num(1)) : nullptr;
       }},
      {"kickTo",
       {P},
       "ball_away",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr { return std::make_unique<KickTo>(a.point(0), 0.0); }},
      {"receivePass",
       {},
       "ball_stopped",
       [](const CommandArgs&, const AbilityContext&) -> Ptr { return std::make_unique<ReceivePass>(); }},
      {"goalShot",
       {},
       "ball_away",
       [](const CommandArgs&, const AbilityContext&) -> Ptr { return std::make_unique<GoalShot>(); }},
      {"holdBall",
       {},
       "cycles",
       [](const CommandArgs&, const AbilityContext&) -> Ptr { return std::make_unique<HoldBall>(1); }},
      {"holdBall",
       {N},
       "cycles",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return a.num(0) >= 1 ? std::make_unique<HoldBall>(static_cast<int>(a.num(0))) : nullptr;
       }},
      {"holdBall",
       {N, P},
       "cycles",
       [](const CommandArgs& a, const AbilityContext&) -> Ptr {
         return a.num(0) >= 1 ? std::make_unique<HoldBall>(static_cast<int>(a.num(0)), a.point(1))
                              : nullptr;
       }},
      {"moveToStratPos",
       {},
       "never",
       [](const CommandArgs&, const AbilityContext& c) -> Ptr {
         return std::make_unique<MoveToStratPos>(c.formation);
       }},
      {"stop", {}, "at_once", [](const CommandArgs&, const AbilityContext&) -> Ptr { return std::make_unique<Stop>(); }},
  };
  return rows;
}

void copy_name(char* dst, std::size_t size, std::string_view src) {
  const std::size_t n = std::min(size - 1, src.size());
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

}  // namespace

std::span<const AbilityEntry> ability_table() { return table(); }

std::vector<bb::AbilityDecl> ability_decls() {
  std::vector<bb::AbilityDecl> out;
  out.reserve(table().size());
  for (const AbilityEntry& e : table()) {
    bb::AbilityDecl d;
    copy_name(d.name, sizeof d.name, e.name);
    copy_name(d.ends, sizeof d.ends, e.ends);
    d.num_params = static_cast<std::uint32_t>(e.params.size());
    std::copy(e.params.begin(), e.params.end(), d.types);
    out.push_back(d);
  }
  return out;
}

}  // namespace icp::agent
