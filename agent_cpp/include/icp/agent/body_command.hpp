#pragma once

#include <string>
#include <variant>

#include "icp/protocol/player_command.hpp"

namespace icp::agent {

/// One primitive body command a cycle (at most one of kick/dash/turn/move/catch),
/// as the protocol's own command values; std::monostate: no command.
/// A restriction of protocol::PlayerCommand, so an ability cannot return a
/// command that is not the body's (init, say, bye, ...).
using BodyCommand = std::variant<std::monostate, protocol::KickCmd, protocol::DashCmd,
                                 protocol::TurnCmd, protocol::MoveCmd, protocol::CatchCmd>;

/// The command as the protocol library prints it, "" for none.
std::string to_protocol(const BodyCommand& command);

}  // namespace icp::agent
