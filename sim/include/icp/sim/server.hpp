#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "icp/protocol/udp_socket.hpp"
#include "icp/sim/game.hpp"
#include "icp/sim/game_log.hpp"
#include "icp/sim/see_message.hpp"

/// The soccer server process: a Game driven over UDP with rcssserver's
/// player protocol (one socket per client after its init) and a trainer port,
/// in real time (one cycle per simulator_step) or synchronous mode (the next
/// cycle starts as soon as every client has sent (done), at the latest after
/// synch_timeout_ms).
namespace icp::sim {

/// A play-mode change the server makes itself after a given cycle, as a
/// trainer's (change_mode ...) answered in that cycle would (scripted
/// referee decisions, e.g. a free kick that interrupts a plan).
struct ModeChange {
  int cycle = 0;
  protocol::PlayMode mode = protocol::PlayMode::PlayOn;
};

/// Parses `CYCLE:MODE[,CYCLE:MODE...]` (e.g. `12:free_kick_r`); throws
/// std::invalid_argument naming the bad part.
std::vector<ModeChange> parse_mode_changes(const std::string& text);

struct ServerOptions {
  std::string host = "127.0.0.1";
  std::uint16_t player_port = 6000;   ///< 0: any free port
  std::uint16_t trainer_port = 6001;  ///< 0: any free port
  bool sync = false;
  std::uint64_t seed = 1;
  int max_cycles = 0;    ///< 0: no limit beyond the scenario's
  std::string log_dir;   ///< empty: no log and no outcome file
  std::string log_name;  ///< base name of the .rcg/.json; default SCENARIO-SEED
  bool quiet = false;
  bool see = false;                ///< also send (see ...) messages (partial observability)
  int wait_clients = -1;           ///< clients to wait for before cycle 0; -1: all external slots
  int connect_timeout_ms = 30000;  ///< then the run ends with outcome "missing_clients"
  std::vector<ModeChange> mode_changes;  ///< applied when the cycle's (done)s are in
};

class Server {
 public:
  /// Binds the ports and opens the log; throws on failure.
  Server(const ServerOptions& options, const protocol::ServerParams& params, Scenario scenario);
  ~Server();

  std::uint16_t player_port() const { return player_socket_.port(); }
  std::uint16_t trainer_port() const { return trainer_socket_.port(); }

  /// Runs until the game ends or `stop` becomes true; writes the outcome.
  /// Returns 0 when the game ended, 2 for missing clients, 3 when the world
  /// stopped being finite (outcome non_finite), 130 when stopped.
  int run(const std::atomic<bool>& stop);

  const Game& game() const { return game_; }
  long protocol_errors() const { return errors_; }
  /// Datagrams refused for being longer than protocol::kMaxMessageSize
  /// (also counted in protocol_errors()).
  long oversized_datagrams() const { return oversized_; }
  /// Datagrams refused for their source: to a per-client port from another
  /// address or port than its client's, to the trainer port from another
  /// than the trainer there, a second init from a source that has a player.
  long stray_datagrams() const { return stray_; }
  /// Sync mode: clients (and a trainer) dropped from the wait set after
  /// kMissedCyclesToDrop consecutive cycles without their (done).
  long dropped_clients() const { return dropped_; }
  long reconnects() const { return reconnects_; }

  /// A client that has not sent (done) for this many consecutive cycles is
  /// no longer waited for: a dead client must not cost synch_timeout_ms a
  /// cycle for the rest of the run.
  static constexpr int kMissedCyclesToDrop = 3;
  std::uint64_t cycles_run() const { return cycles_; }

 private:
  struct Client {
    protocol::UdpSocket socket;
    protocol::Endpoint peer;
    std::size_t player = 0;
    double version = 15.0;  ///< the protocol spoken with it, 15..19
    bool done = false;
    int missed = 0;       ///< consecutive cycles that ended without its (done)
    bool lapsed = false;  ///< dropped from the wait set; back with its next datagram
  };
  struct Trainer {
    protocol::Endpoint peer;
    bool sync = false;  ///< sent (init): waited for in sync mode
    bool done = false;
    bool ear = false;
    bool eye = false;  ///< (eye on): see_global every cycle
    int missed = 0;
  };

  void poll_once(int timeout_ms);
  void on_main_port(const protocol::Datagram& d);
  void on_client(Client& c, const std::string& text);
  void on_trainer(const protocol::Datagram& d);
  /// Refuses (answers, counts, logs) a datagram over the protocol's size;
  /// true when it did, and then nothing of it is parsed.
  bool refuse_oversized(const protocol::Datagram& d, const protocol::UdpSocket& via,
                        const protocol::Endpoint& to);
  /// Refuses (answers `(error WORD)`, counts, logs) a datagram from a source
  /// not entitled to the port it came to; nothing of it is parsed.
  void refuse_stray(const protocol::Datagram& d, const protocol::UdpSocket& via,
                    const std::string& word, const std::string& why);
  bool has_client_at(const protocol::Endpoint& peer) const;
  void add_client(const protocol::Endpoint& peer, std::size_t player, double version,
                  bool reconnect);
  void send_cycle_messages();
  bool all_done() const;
  /// Sync mode, at the end of a cycle's wait: counts who missed it and drops
  /// whoever missed kMissedCyclesToDrop in a row.
  void note_missed_cycle();
  /// The client of player `team` `unum` if it missed the last cycle (or
  /// was dropped), for a reconnect.
  Client* silent_client_of(const std::string& team, int unum);
  void step_cycle();
  void finish(const std::string& reason);
  void info(const std::string& line) const;

  ServerOptions options_;
  protocol::ServerParams params_;
  Game game_;
  protocol::UdpSocket player_socket_;
  protocol::UdpSocket trainer_socket_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::optional<Trainer> trainer_;
  std::unique_ptr<GameLog> log_;
  std::string outcome_path_;
  Rng see_rng_;  ///< the visual sensor's own noise, apart from the physics
  long errors_ = 0;
  long oversized_ = 0;
  long stray_ = 0;
  long dropped_ = 0;
  long reconnects_ = 0;
  std::uint64_t cycles_ = 0;
  bool finished_ = false;
};

}  // namespace icp::sim
