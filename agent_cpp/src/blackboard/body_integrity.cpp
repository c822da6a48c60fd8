#include <cstring>
#include <string>

#include "icp/agent/blackboard/body_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"

namespace icp::agent::bb {
namespace {

std::string index_text(const char* what, std::uint32_t found, std::uint32_t left) {
  return std::string(what) + " is " + std::to_string(found) + ", this body left it at " +
         std::to_string(left);
}

}  // namespace

void BodyBlackboard::check_integrity() const {
  std::string what;
  Header found = seg_->header;
  found.magic = __atomic_load_n(&seg_->header.magic, __ATOMIC_ACQUIRE);
  const Header want = expected_header();
  const std::uint32_t commands = seg_->commands.size();
  const std::uint32_t events = seg_->events.size();
  if (found.magic != kMagic) {
    what = "its magic number was overwritten";
  } else if (std::memcmp(&found, &want, sizeof(Header)) != 0) {
    what = "its header no longer describes this layout";
  } else if (seg_->world.sequence() != world_sequence_) {
    what = index_text("the world's sequence", seg_->world.sequence(), world_sequence_);
  } else if (seg_->commands.popped() != command_tail_) {
    what = index_text("the command queue's read index", seg_->commands.popped(), command_tail_);
  } else if (commands > seg_->commands.capacity()) {
    what = "the command queue holds " + std::to_string(commands) + " commands, its capacity is " +
           std::to_string(seg_->commands.capacity());
  } else if (seg_->events.pushed() != event_head_) {
    what = index_text("the event queue's write index", seg_->events.pushed(), event_head_);
  } else if (events > seg_->events.capacity()) {
    what = "the event queue holds " + std::to_string(events) + " events, its capacity is " +
           std::to_string(seg_->events.capacity());
  } else if (seg_->abilities.count.load(std::memory_order_relaxed) != ability_count_) {
    what = "its ability table was rewritten";
  } else {
    return;
  }
  throw BlackboardError(ErrorKind::kCorrupt, "blackboard '" + shm_.name() + "' is corrupt: " +
                                                 what + " (written by someone else)");
}

}  // namespace icp::agent::bb
