#include "icp/agent/blackboard/controller_blackboard.hpp"

#include <unistd.h>

#include <algorithm>
#include <new>

#include "icp/agent/blackboard/error.hpp"
#include "robust_mutex.hpp"

namespace icp::agent::bb {

ControllerBlackboard::ControllerBlackboard(const std::string& name) {
  shm_ = ShmSegment::open(name);
  if (shm_.size() < sizeof(Header))
    throw BlackboardError(ErrorKind::kNotABlackboard,
                          "'" + name + "' is too small to be an ICPGolog blackboard");
  const auto* raw = static_cast<const Header*>(shm_.data());
  Header found = *raw;
  found.magic = __atomic_load_n(&raw->magic, __ATOMIC_ACQUIRE);
  if (found.magic == 0)
    throw BlackboardError(ErrorKind::kNotReady,
                          "blackboard '" + name + "' is still being initialised by its body");
  check_header(found, name, "the body (basic agent)", "this controller (foreign library)");
  if (shm_.size() < sizeof(Segment))
    throw BlackboardError(ErrorKind::kNotABlackboard, "blackboard '" + name + "' is truncated");
  seg_ = std::launder(static_cast<Segment*>(shm_.data()));
  switch (detail::lock_for(seg_->live.controller_mutex, 300)) {
    case detail::LockResult::kTimeout: {
      const auto pid = seg_->live.controller_pid.load();
      seg_ = nullptr;
      throw BlackboardError(
          ErrorKind::kBusy,
          "blackboard '" + name + "' already has a controller (pid " + std::to_string(pid) + ")");
    }
    case detail::LockResult::kLocked:
    case detail::LockResult::kPreviousOwnerDied:
      break;
  }
  seg_->events.clear();
  generation_ = seg_->live.controller_generation.fetch_add(1) + 1;
  seg_->live.controller_pid.store(static_cast<std::int32_t>(getpid()));
}

ControllerBlackboard::~ControllerBlackboard() {
  if (seg_ == nullptr) return;
  // A newer controller (e.g. opened by the same thread over a leaked handle) owns it now:
  // its pid stays. The mutex is unlocked whatever the generation, if this thread holds it
  // (an error-checking mutex refuses anyone else): the segment is unmapped next, and a
  // robust mutex left locked would keep this thread's robust list pointing into it.
  if (seg_->live.controller_generation.load() == generation_) seg_->live.controller_pid.store(0);
  pthread_mutex_unlock(&seg_->live.controller_mutex);
}

std::vector<AbilityDecl> ControllerBlackboard::abilities() const {
  const std::uint32_t n =
      std::min(seg_->abilities.count.load(std::memory_order_acquire), kMaxAbilities);
  return {seg_->abilities.rows, seg_->abilities.rows + n};
}

WorldSnapshot ControllerBlackboard::world() const {
  for (;;) {
    for (int i = 0; i < 100000; ++i) {
      if (seg_->world.try_read(last_world_)) return last_world_;
#if defined(__x86_64__)
      __builtin_ia32_pause();
#endif
    }
    // A writer that died mid-write leaves the sequence odd: give the last good one.
    if (body().state != PeerState::kAttached) return last_world_;
  }
}

bool ControllerBlackboard::send(Command command) {
  command.controller_generation = generation_;
  return seg_->commands.push(command);
}

std::optional<Event> ControllerBlackboard::pop_event() { return seg_->events.pop(); }

bool ControllerBlackboard::wait_event(std::int64_t timeout_ns) {
  return seg_->events.wait(timeout_ns);
}

void ControllerBlackboard::report_ready() {
  // Release: the body that sees the report also sees the commands queued before it.
  seg_->live.controller_ready.store(seg_->events.popped(), std::memory_order_release);
  futex_wake_all(seg_->live.controller_ready);
}

std::uint32_t ControllerBlackboard::event_overflows() const { return seg_->events.overflows(); }

PeerStatus ControllerBlackboard::body() const {
  PeerStatus s;
  s.generation = seg_->live.body_generation.load();
  s.pid = seg_->live.body_pid.load();
  const bool exited =
      seg_->live.body_state.load() == static_cast<std::uint32_t>(BodyState::kExited);
  s.state = detail::peer_state(seg_->live.body_mutex, exited);
  return s;
}

}  // namespace icp::agent::bb
