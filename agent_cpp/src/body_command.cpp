#include "icp/agent/body_command.hpp"

#include "icp/agent/commands.hpp"

namespace icp::agent {

std::string BodyCommand::to_protocol() const {
  switch (kind) {
    case kKick: return cmd::kick(a, b);
    case kDash: return cmd::dash(a);
    case kTurn: return cmd::turn(a);
    case kMove: return cmd::move(a, b);
    case kNone: break;
  }
  return {};
}

}  // namespace icp::agent
