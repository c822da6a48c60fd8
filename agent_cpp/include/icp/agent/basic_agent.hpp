#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "icp/agent/ability.hpp"
#include "icp/agent/blackboard/body_blackboard.hpp"
#include "icp/agent/formation.hpp"
#include "icp/agent/formation_play.hpp"
#include "icp/agent/log.hpp"
#include "icp/agent/world_model.hpp"
#include "icp/protocol/sexp.hpp"
#include "icp/protocol/udp_client.hpp"

namespace icp::agent {

/// Everything needed to start one basic agent.
struct AgentConfig {
  std::string team = "icp";
  int unum = 1;  ///< expected uniform number (the server assigns it; also names the blackboard)
  bool goalie = false;
  bool reconnect =
      false;  ///< take over player `unum` with (reconnect TEAM UNUM) instead of (init ...)
  std::string host = "127.0.0.1";
  int port = 6000;
  std::string blackboard;  ///< default /icp_bb_<team>_<unum>
  bool sync = false;       ///< act on (think) only; also switched on by the first (think)
  int version = 15;
  double server_timeout_s = 10.0;  ///< give up when the server is silent this long
  double ball_filter = 1.0;        ///< 1: full state as is; < 1: blend with prediction
  /// Before connecting, wait this long for a controller to attach (0: don't).
  double await_controller_s = 0.0;
  /// Synchronous lockstep (0: off): on (think) the body acts, then waits at
  /// most this long for an attached controller to report (bb_ready) that it
  /// has dealt with every event of the cycle before it answers (done); the
  /// commands queued until then start in the next cycle.
  int wait_controller_ms = 0;
  /// A formation file (docs/AGENT.md, "Formations"): moveToStratPos uses it,
  /// and while no controller is attached the body plays by it (FormationPlay).
  std::string formation;
};

/// The body of one player: connects to the soccer server, keeps the world
/// model, publishes it on the blackboard every cycle, runs the ability the
/// controller asked for, and reports its events.
class BasicAgent {
 public:
  /// Creates the blackboard (throws bb::BlackboardError) and the socket;
  /// reads the formation (throws FormationError).
  BasicAgent(AgentConfig config, Logger& log);

  /// Sends init and waits for the server's answer; throws std::runtime_error.
  void connect();
  /// The same, given up as soon as `stop` is set (a SIGTERM while waiting
  /// for the controller or the server): false then, and nothing was sent
  /// but the init.
  bool connect(const std::atomic<bool>& stop);
  /// Runs until `stop` is set or the server falls silent; returns an exit
  /// code (0, or 3 when the server went silent before the referee's time_over).
  /// A corrupt blackboard stops the running ability, says (bye) to the server
  /// and rethrows its bb::BlackboardError (kCorrupt): the body never goes on
  /// with a segment someone else wrote into.
  int run(const std::atomic<bool>& stop);

  const WorldModel& world() const { return wm_; }
  const std::string& blackboard_name() const { return bb_.name(); }
  /// Called after each full state is taken in (tests and tracing).
  void set_cycle_hook(std::function<void(const WorldModel&)> hook) { hook_ = std::move(hook); }

  static std::string default_blackboard_name(const std::string& team, int unum);

 private:
  int serve(const std::atomic<bool>& stop);
  void on_fullstate(const protocol::FullState& fs);
  void act();
  bool lockstep() const { return sync_ && config_.wait_controller_ms > 0; }
  std::optional<bb::Command> next_command(const bb::PeerStatus& controller);
  void await_controller();
  void log_lockstep() const;
  /// Throws, naming server::fullstate_SIDE, when `server_param` says this side gets no full state.
  void refuse_without_fullstate(const protocol::SExp& server_param);
  /// Queues an event in the outbox; flush_events() sends the outbox in one batch.
  void push(std::uint32_t kind, std::uint64_t id, const char* text, const std::string& reason = {},
            int player = 0);
  void flush_events();
  void end_current(bool ok, const std::string& reason);

  AgentConfig config_;
  Logger& log_;
  bb::BodyBlackboard bb_;
  protocol::UdpClient socket_;
  WorldModel wm_;
  std::shared_ptr<const Formation> formation_;
  std::unique_ptr<FormationPlay> formation_play_;  ///< without a controller, with a formation
  std::unique_ptr<Ability> current_;
  std::uint64_t current_id_ = 0;
  std::uint32_t current_generation_ = 0;
  bb::PeerState controller_state_ = bb::PeerState::kAbsent;
  bool sync_ = false;
  bool acted_ = true;       ///< acted on the latest full state (the server's clock may stand still)
  bool time_over_ = false;  ///< the referee called time_over
  std::uint64_t dropped_ = 0;      ///< events refused in a row (queue full)
  std::vector<bb::Event> outbox_;  ///< events not yet on the blackboard
  /// Lockstep: the commands queued up to the controller's report of the last
  /// cycle, started in this one (never those it queues while this cycle runs).
  std::deque<bb::Command> next_commands_;
  std::uint64_t lockstep_cycles_ = 0;
  std::uint64_t lockstep_late_ = 0;  ///< cycles ended without the controller's report
  std::function<void(const WorldModel&)> hook_;
};

}  // namespace icp::agent
