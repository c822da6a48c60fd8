#pragma once

#include <optional>
#include <string>

#include "icp/sim/world.hpp"

/// The world's invariant that Box2D relies on: every number is finite. A
/// NaN or infinity inside Box2D poisons every body it touches and makes its
/// time of impact loop for ever, so the game checks after every step and
/// ends the run rather than step such a world again.
namespace icp::sim {

/// The first quantity of the world that is not finite, as a double or as
/// the float Box2D would get (|x| > FLT_MAX) ("ball position (nan, 0)",
/// "player l 2 velocity (inf, 0)"), or nullopt when all are finite.
std::optional<std::string> non_finite_state(const World& world);

}  // namespace icp::sim
