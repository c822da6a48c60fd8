#pragma once

#include <optional>
#include <span>
#include <string>

#include "icp/agent/blackboard/layout.hpp"
#include "icp/agent/blackboard/peer_status.hpp"
#include "icp/agent/blackboard/shm_segment.hpp"

/// The body's side of the blackboard: owns the segment, publishes the world,
/// consumes commands, produces events, watches the controller.
namespace icp::agent::bb {

class BodyBlackboard {
 public:
  /// Creates segment `name` (mode 0600), or takes over an existing one left
  /// by a body that died (its generation is then incremented, pending
  /// commands dropped). Throws BlackboardError: kVersionMismatch if the
  /// existing segment has another layout, kBusy if a live body holds it.
  /// `abilities` is the table the controller reads at attach time (at most
  /// kMaxAbilities rows); it is written before the segment is marked ready.
  explicit BodyBlackboard(const std::string& name, std::span<const AbilityDecl> abilities = {});
  ~BodyBlackboard();  ///< marks the body exited, releases it, unlinks the name
  BodyBlackboard(const BodyBlackboard&) = delete;
  BodyBlackboard& operator=(const BodyBlackboard&) = delete;

  const std::string& name() const { return shm_.name(); }
  /// This body's generation (1 for a fresh segment, +1 per restart).
  std::uint32_t generation() const;

  void publish(const WorldSnapshot& world);
  /// Next command of the current controller (older generations are dropped).
  std::optional<Command> pop_command();
  /// Blocks at most `timeout_ns` for a command; true if one is pending.
  bool wait_command(std::int64_t timeout_ns);
  /// False when the event queue is full (counted, the controller reports it).
  bool push_event(const Event& event);
  /// Pushes `events` at once: the controller takes all of them in one batch
  /// (those that do not fit are refused and counted). Returns how many went in.
  std::size_t push_events(std::span<const Event> events);

  /// Synchronous lockstep: blocks at most `timeout_ns` until the controller
  /// reports that it has dealt with every event pushed so far (its commands
  /// for them are then queued). False on timeout or when no controller is
  /// attached (a dead one is noticed within 10 ms).
  bool wait_controller_ready(std::int64_t timeout_ns) const;

  /// Probes the controller's liveness mutex (non-blocking, ~100 ns).
  PeerStatus controller() const;

  /// Throws BlackboardError(kCorrupt), naming what, when the segment was
  /// written by someone other than this body and its controller: a header
  /// that is no longer the layout's, a world sequence or a queue index of
  /// this body's that is not what it left, a queue holding more than its
  /// capacity, an ability table larger than written. publish, pop_command
  /// and push_event(s) check first, so a corrupt segment never makes the
  /// body loop over garbage.
  void check_integrity() const;

  /// Test hook: the raw segment.
  Segment& segment() const { return *seg_; }

 private:
  /// Unlocks the body's mutex if this body holds it (a constructor failing).
  void release_lock();
  /// Records the indices this body owns, as it leaves them.
  void remember_own_indices();

  ShmSegment shm_;
  Segment* seg_ = nullptr;
  bool locked_ = false;
  // What only this body writes, as it last left it (check_integrity).
  std::uint32_t world_sequence_ = 0;
  std::uint32_t command_tail_ = 0;
  std::uint32_t event_head_ = 0;
  std::uint32_t ability_count_ = 0;
};

}  // namespace icp::agent::bb
