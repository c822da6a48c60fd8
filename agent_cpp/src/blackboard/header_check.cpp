#include <string>

#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"

namespace icp::agent::bb {
namespace {

void check_field(const std::string& name, const char* field, std::uint64_t found,
                 std::uint64_t expected, const char* who_wrote, const char* who_reads) {
  if (found == expected) return;
  throw BlackboardError(
      ErrorKind::kVersionMismatch,
      "blackboard '" + name + "': " + field + " is " + std::to_string(found) + " as written by " +
          who_wrote + ", but " + who_reads + " uses " + std::to_string(expected) +
          " (layout version " + std::to_string(kLayoutVersion) +
          "); rebuild the basic agent and the foreign library from the same sources");
}

}  // namespace

void ControllerBlackboard::check_header(const Header& found, const std::string& name,
                                        const char* who_wrote, const char* who_reads) {
  const Header want = expected_header();
  if (found.magic != kMagic)
    throw BlackboardError(ErrorKind::kNotABlackboard,
                          "'" + name + "' is not an ICPGolog blackboard (bad magic number)");
  if (found.layout_version != want.layout_version)
    throw BlackboardError(ErrorKind::kVersionMismatch,
                          "blackboard '" + name + "' has layout version " +
                              std::to_string(found.layout_version) + " (written by " + who_wrote +
                              "), but " + who_reads + " speaks layout version " +
                              std::to_string(want.layout_version));
  check_field(name, "the header size", found.header_size, want.header_size, who_wrote, who_reads);
  check_field(name, "the segment size", found.segment_size, want.segment_size, who_wrote,
              who_reads);
  check_field(name, "the world snapshot size", found.world_size, want.world_size, who_wrote,
              who_reads);
  check_field(name, "the command size", found.command_size, want.command_size, who_wrote,
              who_reads);
  check_field(name, "the event size", found.event_size, want.event_size, who_wrote, who_reads);
  check_field(name, "the command queue capacity", found.command_capacity, want.command_capacity,
              who_wrote, who_reads);
  check_field(name, "the event queue capacity", found.event_capacity, want.event_capacity,
              who_wrote, who_reads);
}

}  // namespace icp::agent::bb
