#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "icp/agent/ability.hpp"
#include "icp/agent/formation.hpp"
#include "icp/agent/blackboard/layout.hpp"

namespace icp::agent {

/// The parameters of a blackboard command, read by position.
class CommandArgs {
 public:
  explicit CommandArgs(const bb::Command& c) : c_(c) {}
  std::size_t size() const { return c_.num_params; }
  double num(std::size_t i) const { return c_.params[i].x; }
  Vec2 point(std::size_t i) const { return {c_.params[i].x, c_.params[i].y}; }
  std::string atom(std::size_t i) const;
  /// The declared type parameter i has (kNone for an empty slot).
  bb::ParamType type(std::size_t i) const;

 private:
  const bb::Command& c_;
};

/// What the body gives the abilities besides the command: its formation
/// (`icp_agent --formation FILE`; null without one).
struct AbilityContext {
  std::shared_ptr<const Formation> formation;
};

/// One signature of an ability: the single declaration of its name, its
/// parameter types, how it ends, and how it is built. Value checks that a
/// type cannot express (a tolerance > 0, a known pass mode) are the
/// builder's: it returns nullptr for bad values.
struct AbilityEntry {
  std::string_view name;
  std::vector<bb::ParamType> params;
  std::string_view ends;  ///< e.g. "sent" (done in the cycle it is sent), "ball_away"
  std::unique_ptr<Ability> (*build)(const CommandArgs&, const AbilityContext&);
};

/// Every ability of the basic agent, a row per signature (docs/AGENT.md).
std::span<const AbilityEntry> ability_table();

/// The table as the body publishes it on the blackboard.
std::vector<bb::AbilityDecl> ability_decls();

}  // namespace icp::agent
