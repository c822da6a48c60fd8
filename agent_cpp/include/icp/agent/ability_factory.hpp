#pragma once

#include <memory>
#include <string>

#include "icp/agent/ability.hpp"
#include "icp/agent/blackboard/layout.hpp"

namespace icp::agent {

/// Builds the ability a blackboard command names, checking its parameters
/// against the ability table (ability_table.hpp). On bad input returns nullptr and sets
/// `reason` to `unknown_ability` or `bad_params`.
std::unique_ptr<Ability> make_ability(const bb::Command& command, std::string& reason);

}  // namespace icp::agent
