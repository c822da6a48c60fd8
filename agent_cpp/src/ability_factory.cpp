#include "icp/agent/ability_factory.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>

#include "icp/agent/ability_table.hpp"

namespace icp::agent {
namespace {

bool matches(const AbilityEntry& e, const CommandArgs& args) {
  if (args.size() != e.params.size()) return false;
  for (std::size_t i = 0; i < e.params.size(); ++i)
    if (args.type(i) != e.params[i]) return false;
  return true;
}

}  // namespace

std::unique_ptr<Ability> make_ability(const bb::Command& command, std::string& reason,
                                      const AbilityContext& context) {
  const std::string_view name(command.ability, strnlen(command.ability, sizeof command.ability));
  const CommandArgs args(command);
  bool known = false;
  for (const AbilityEntry& e : ability_table()) {
    if (e.name != name) continue;
    known = true;
    if (!matches(e, args)) continue;
    auto ability = e.build(args, context);
    reason = ability ? "" : "bad_params";
    return ability;
  }
  reason = known ? "bad_params" : "unknown_ability";
  return nullptr;
}

}  // namespace icp::agent
