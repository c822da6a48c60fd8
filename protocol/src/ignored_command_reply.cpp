#include "icp/protocol/ignored_command_reply.hpp"

namespace icp::protocol {

std::string rcssserver_reply(const IgnoredCmd& command) {
  if (command.name == "synch_see") return "(ok synch_see)";
  if (command.name == "gaussian_see") return "(ok gaussian_see)";
  if (command.name == "compression") return "(warning compression_unsupported)";
  // The parser has checked clang's one argument is (ver MIN MAX).
  if (command.name == "clang" && command.args.size() == 1) {
    return "(ok clang " + command.args[0] + ")";
  }
  return {};
}

}  // namespace icp::protocol
