#include "icp/agent/blackboard/layout.hpp"

#include "icp/agent/blackboard/peer_status.hpp"

namespace icp::agent::bb {

static_assert(std::atomic<std::uint32_t>::is_always_lock_free);
static_assert(std::is_trivially_copyable_v<WorldSnapshot>);
static_assert(std::is_trivially_copyable_v<Command>);
static_assert(std::is_trivially_copyable_v<Event>);

Header expected_header() {
  Header h;
  h.magic = kMagic;
  h.layout_version = kLayoutVersion;
  h.header_size = sizeof(Header);
  h.segment_size = sizeof(Segment);
  h.world_size = sizeof(WorldSnapshot);
  h.command_size = sizeof(Command);
  h.event_size = sizeof(Event);
  h.command_capacity = kCommandCapacity;
  h.event_capacity = kEventCapacity;
  return h;
}

const char* to_string(PeerState state) {
  switch (state) {
    case PeerState::kAttached:
      return "attached";
    case PeerState::kAbsent:
      return "absent";
    case PeerState::kDied:
      return "died";
  }
  return "unknown";
}

}  // namespace icp::agent::bb
