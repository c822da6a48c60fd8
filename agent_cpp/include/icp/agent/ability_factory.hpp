#pragma once

#include <memory>
#include <string>

#include "icp/agent/ability.hpp"
#include "icp/agent/ability_table.hpp"
#include "icp/agent/blackboard/layout.hpp"

namespace icp::agent {

/// Builds the ability a blackboard command names, checking its parameters
/// against the ability table (ability_table.hpp). On bad input returns nullptr and sets
/// `reason` to `unknown_ability` or `bad_params`. `context` is what the body
/// has besides the command (its formation, for moveToStratPos).
std::unique_ptr<Ability> make_ability(const bb::Command& command, std::string& reason,
                                      const AbilityContext& context = {});

}  // namespace icp::agent
