#include "icp/agent/body_command.hpp"

#include "icp/protocol/command_printer.hpp"

namespace icp::agent {

std::optional<protocol::PlayerCommand> BodyCommand::to_command() const {
  switch (kind) {
    case kKick:
      return protocol::KickCmd{a, b};
    case kDash:
      return protocol::DashCmd{a, 0.0};
    case kTurn:
      return protocol::TurnCmd{a};
    case kMove:
      return protocol::MoveCmd{a, b};
    case kNone:
      break;
  }
  return std::nullopt;
}

std::string BodyCommand::to_protocol() const {
  const auto command = to_command();
  return command ? protocol::format_command(*command) : std::string();
}

}  // namespace icp::agent
