#pragma once

#include <optional>
#include <string>
#include <vector>

#include "icp/agent/blackboard/layout.hpp"
#include "icp/agent/blackboard/peer_status.hpp"
#include "icp/agent/blackboard/shm_segment.hpp"

/// The controller's (Prolog's) side of the blackboard: reads the world,
/// produces commands, consumes events, watches the body.
namespace icp::agent::bb {

class ControllerBlackboard {
 public:
  /// Opens segment `name` and attaches as its only controller. Throws
  /// BlackboardError (kNotFound, kNotABlackboard, kNotReady,
  /// kVersionMismatch naming both versions, kBusy if a controller is attached).
  /// Pending events of an earlier controller are discarded.
  explicit ControllerBlackboard(const std::string& name);
  ~ControllerBlackboard();  ///< detaches (the body sees the controller absent)
  ControllerBlackboard(const ControllerBlackboard&) = delete;
  ControllerBlackboard& operator=(const ControllerBlackboard&) = delete;

  const std::string& name() const { return shm_.name(); }
  std::uint32_t generation() const { return generation_; }

  /// The latest snapshot, never torn; if the body died in the middle of a
  /// write, the last one read before.
  WorldSnapshot world() const;
  /// The body's ability table (empty if the body declared none).
  std::vector<AbilityDecl> abilities() const;
  /// Stamps the controller generation; false when the command queue is full.
  bool send(Command command);
  std::optional<Event> pop_event();
  /// Blocks at most `timeout_ns` for an event; true if one is pending.
  bool wait_event(std::int64_t timeout_ns);
  /// Synchronous lockstep: tells the body that every event taken so far has
  /// been dealt with (and the commands for them are queued), so it may end
  /// the cycle. Called when the controller blocks for more events.
  void report_ready();
  /// Events the body could not queue because the queue was full, since creation.
  std::uint32_t event_overflows() const;

  /// Probes the body's liveness mutex (non-blocking).
  PeerStatus body() const;

  /// Checks a header against this build's layout; throws kVersionMismatch /
  /// kNotABlackboard with a message naming `who_wrote` and `who_reads`.
  static void check_header(const Header& found, const std::string& name, const char* who_wrote,
                           const char* who_reads);

 private:
  ShmSegment shm_;
  Segment* seg_ = nullptr;
  std::uint32_t generation_ = 0;
  mutable WorldSnapshot last_world_;
};

}  // namespace icp::agent::bb
