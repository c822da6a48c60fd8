#include "icp/agent/body_command.hpp"

#include "icp/protocol/command_printer.hpp"
#include "icp/protocol/overloaded.hpp"

namespace icp::agent {

std::string to_protocol(const BodyCommand& command) {
  return std::visit(
      protocol::Overloaded{
          [](std::monostate) { return std::string(); },
          [](const auto& cmd) { return protocol::format_command(protocol::PlayerCommand{cmd}); },
      },
      command);
}

}  // namespace icp::agent
