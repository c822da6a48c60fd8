#include "icp/agent/blackboard/body_blackboard.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <new>
#include <string>

#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"
#include "robust_mutex.hpp"

namespace icp::agent::bb {
namespace {

std::uint64_t load_magic(const Header& h) { return __atomic_load_n(&h.magic, __ATOMIC_ACQUIRE); }

void write_abilities(AbilityTable& table, std::span<const AbilityDecl> abilities) {
  if (abilities.size() > kMaxAbilities)
    throw BlackboardError(ErrorKind::kSystem,
                          "ability table has " + std::to_string(abilities.size()) +
                              " rows, the blackboard holds " + std::to_string(kMaxAbilities));
  table.count.store(0, std::memory_order_relaxed);
  std::copy(abilities.begin(), abilities.end(), table.rows);
  table.count.store(static_cast<std::uint32_t>(abilities.size()), std::memory_order_release);
}

}  // namespace

BodyBlackboard::BodyBlackboard(const std::string& name, std::span<const AbilityDecl> abilities) {
  bool existed = false;
  shm_ = ShmSegment::create(name, sizeof(Segment), existed);
  if (!existed) {
    seg_ = new (shm_.data()) Segment();
    try {
      detail::init_robust(seg_->live.body_mutex);
      detail::init_robust(seg_->live.controller_mutex);
      detail::lock_for(seg_->live.body_mutex, 0);
    } catch (...) {
      shm_.unlink();  // never leave a half-made segment behind
      throw;
    }
    locked_ = true;
    seg_->live.body_generation.store(1);
    seg_->live.controller_generation.store(0);
    seg_->live.controller_pid.store(0);
    seg_->live.body_pid.store(static_cast<std::int32_t>(getpid()));
    seg_->live.body_state.store(static_cast<std::uint32_t>(BodyState::kRunning));
    try {
      write_abilities(seg_->abilities, abilities);
    } catch (...) {
      release_lock();
      shm_.unlink();
      throw;
    }
    Header h = expected_header();
    h.magic = 0;
    seg_->header = h;
    __atomic_store_n(&seg_->header.magic, kMagic, __ATOMIC_RELEASE);
    remember_own_indices();
    return;
  }
  // Someone left a segment of that name: take it over if it is ours and its body is gone.
  shm_ = ShmSegment::open(name);
  if (shm_.size() < sizeof(Header))
    throw BlackboardError(ErrorKind::kNotABlackboard,
                          "'" + name + "' exists but is too small to be a blackboard");
  Header found = *static_cast<const Header*>(shm_.data());
  found.magic = load_magic(*static_cast<const Header*>(shm_.data()));
  ControllerBlackboard::check_header(found, name, "an earlier body", "this body");
  if (shm_.size() < sizeof(Segment))
    throw BlackboardError(ErrorKind::kNotABlackboard, "blackboard '" + name + "' is truncated");
  seg_ = std::launder(static_cast<Segment*>(shm_.data()));
  switch (detail::lock_for(seg_->live.body_mutex, 500)) {
    case detail::LockResult::kTimeout: {
      const auto pid = seg_->live.body_pid.load();
      seg_ = nullptr;
      throw BlackboardError(ErrorKind::kBusy, "blackboard '" + name +
                                                  "' is in use by a running body (pid " +
                                                  std::to_string(pid) + ")");
    }
    case detail::LockResult::kLocked:
    case detail::LockResult::kPreviousOwnerDied:
      break;
  }
  locked_ = true;
  seg_->live.body_pid.store(static_cast<std::int32_t>(getpid()));
  seg_->commands.clear();
  seg_->world.repair();
  try {
    write_abilities(seg_->abilities, abilities);
  } catch (...) {
    release_lock();
    throw;
  }
  seg_->live.body_generation.fetch_add(1);
  seg_->live.body_state.store(static_cast<std::uint32_t>(BodyState::kRunning));
  remember_own_indices();
}

void BodyBlackboard::remember_own_indices() {
  world_sequence_ = seg_->world.sequence();
  command_tail_ = seg_->commands.popped();
  event_head_ = seg_->events.pushed();
  ability_count_ = seg_->abilities.count.load(std::memory_order_relaxed);
}

void BodyBlackboard::release_lock() {
  // A constructor that throws runs no destructor, and the segment is
  // unmapped with it: a robust mutex left locked stays on this thread's
  // robust list, which glibc then walks into unmapped memory (SIGSEGV at
  // the thread's next robust lock or unlock).
  if (locked_) pthread_mutex_unlock(&seg_->live.body_mutex);
  locked_ = false;
}

BodyBlackboard::~BodyBlackboard() {
  if (seg_ == nullptr) return;
  // The name goes first: a controller that sees the body exited finds it gone.
  shm_.unlink();
  seg_->live.body_state.store(static_cast<std::uint32_t>(BodyState::kExited));
  if (locked_) pthread_mutex_unlock(&seg_->live.body_mutex);
  // Wake a controller blocked on events so that it notices at once.
  seg_->events.wake_consumer();
}

std::uint32_t BodyBlackboard::generation() const { return seg_->live.body_generation.load(); }

void BodyBlackboard::publish(const WorldSnapshot& world) {
  check_integrity();
  seg_->world.write(world);
  world_sequence_ = seg_->world.sequence();
}

std::optional<Command> BodyBlackboard::pop_command() {
  check_integrity();
  std::optional<Command> found;
  while (auto c = seg_->commands.pop()) {
    if (c->controller_generation == seg_->live.controller_generation.load()) {
      found = c;
      break;
    }
  }
  command_tail_ = seg_->commands.popped();
  return found;
}

bool BodyBlackboard::wait_command(std::int64_t timeout_ns) {
  return seg_->commands.wait(timeout_ns);
}

bool BodyBlackboard::push_event(const Event& event) {
  check_integrity();
  const bool pushed = seg_->events.push(event);
  event_head_ = seg_->events.pushed();
  return pushed;
}

std::size_t BodyBlackboard::push_events(std::span<const Event> events) {
  check_integrity();
  const std::size_t n =
      seg_->events.push_all(events.data(), static_cast<std::uint32_t>(events.size()));
  event_head_ = seg_->events.pushed();
  return n;
}

bool BodyBlackboard::wait_controller_ready(std::int64_t timeout_ns) const {
  using clock = std::chrono::steady_clock;
  constexpr std::int64_t kSliceNs = 10'000'000;  // liveness is probed between slices
  const auto deadline = clock::now() + std::chrono::nanoseconds(timeout_ns);
  std::atomic<std::uint32_t>& ready = seg_->live.controller_ready;
  for (;;) {
    const std::uint32_t seen = ready.load(std::memory_order_acquire);
    // Wrapping counters: ready when the report is not behind what was pushed.
    if (static_cast<std::int32_t>(seen - seg_->events.pushed()) >= 0) return true;
    if (controller().state != PeerState::kAttached) return false;
    const std::int64_t left =
        std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - clock::now()).count();
    if (left <= 0) return false;
    futex_wait(ready, seen, std::min(left, kSliceNs));
  }
}

PeerStatus BodyBlackboard::controller() const {
  PeerStatus s;
  s.generation = seg_->live.controller_generation.load();
  s.pid = seg_->live.controller_pid.load();
  // A controller that detaches cleanly clears its pid first.
  s.state = detail::peer_state(seg_->live.controller_mutex, s.pid == 0);
  return s;
}

}  // namespace icp::agent::bb
