#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "icp/protocol/player_command.hpp"
#include "icp/sim/referee.hpp"
#include "icp/sim/scenario.hpp"
#include "icp/sim/world.hpp"

/// One game: the world, the referee, the scenario's players (external slots
/// and bots) and its end conditions, without any networking. Commands are
/// queued with submit() and executed at the next step() in player order
/// (left team first, then right, each in scenario order), so a run depends
/// only on the scenario, the seed and the commands of each cycle.
namespace icp::sim {

/// The player commands that act on the body: at most one a cycle.
using BodyCommand = std::variant<protocol::DashCmd, protocol::TurnCmd, protocol::KickCmd,
                                 protocol::MoveCmd, protocol::CatchCmd, protocol::TackleCmd>;

struct Outcome {
  std::string name;  ///< goal_l, goal_r, controlled, intercepted, cycle_limit, time_over, ...
  int cycle = 0;
};

/// A kick that reached the ball, for the outcome's history.
struct KickEvent {
  int cycle = 0;
  char side = 'l';
  int unum = 0;
};

/// A say command heard by the others.
struct Said {
  std::size_t speaker = 0;
  std::string message;
};

class Game {
 public:
  Game(const protocol::ServerParams& params, Scenario scenario, std::uint64_t seed);

  const protocol::ServerParams& params() const { return params_; }
  const Scenario& scenario() const { return scenario_; }
  World& world() { return world_; }
  const World& world() const { return world_; }
  const Referee& referee() const { return referee_; }
  int time() const { return time_; }
  protocol::PlayMode play_mode() const { return referee_.mode(); }
  /// The team's name; empty while no client has named an unnamed team.
  const std::string& team_name(char side) const { return team_names_[side == 'l' ? 0 : 1]; }

  /// Assigns a free external slot to a client that sent (init TEAM ...):
  /// the team named TEAM, else the first team without a name (which takes
  /// TEAM); within it the first free goalie slot when `goalie`, else the
  /// first free slot in scenario order. Returns the player index.
  std::optional<std::size_t> claim(const std::string& team, bool goalie);
  /// (reconnect TEAM UNUM): the free external slot with that number.
  std::optional<std::size_t> reclaim(const std::string& team, int unum);
  /// The client left: the player is parked and disabled.
  void release(std::size_t player);
  bool is_external(std::size_t player) const { return slots_.at(player).spec.external; }
  bool is_claimed(std::size_t player) const { return slots_.at(player).claimed; }
  std::size_t external_slot_count() const;
  std::size_t claimed_slot_count() const;
  /// Player index of (side, unum), if it exists.
  std::optional<std::size_t> find_player(char side, int unum) const;

  /// Queues a player command for the next step. The first body command
  /// (dash, turn, kick, move, catch) of a cycle wins, as in rcssserver.
  void submit(std::size_t player, const protocol::PlayerCommand& command);

  // Trainer commands, effective at once.
  void trainer_move_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel);
  bool trainer_move_player(char side, int unum, const Eigen::Vector2d& pos,
                           std::optional<double> body, std::optional<Eigen::Vector2d> vel);
  void trainer_change_mode(protocol::PlayMode mode);
  void trainer_start();
  void trainer_recover();

  /// Runs one cycle: bots decide, commands execute, physics, stamina, time
  /// advances, the referee judges, end conditions are checked. A world that
  /// is no longer finite ends the game at once with outcome `non_finite`
  /// (failure() names the quantity), before the referee or Box2D see it.
  void step();

  const std::optional<Outcome>& outcome() const { return outcome_; }
  /// Why the game ended with outcome `non_finite` ("ball position (nan, 0)");
  /// empty otherwise.
  const std::string& failure() const { return failure_; }
  /// Ends the game with `name` unless it has ended already.
  void end(const std::string& name);

  /// Referee calls since the last take (for hear messages and the log).
  std::vector<RefereeCall> take_calls();
  /// Say messages of the last step.
  const std::vector<Said>& said() const { return said_; }
  /// Every kick and every referee call of the game so far.
  const std::vector<KickEvent>& kick_history() const { return kick_history_; }
  const std::vector<RefereeCall>& call_history() const { return call_history_; }

 private:
  struct Slot {
    SlotSpec spec;
    bool claimed = false;
  };
  struct Pending {
    std::optional<BodyCommand> body;
    std::optional<double> neck;
    std::optional<protocol::ChangeViewCmd> view;
    std::vector<protocol::ChangeFocusCmd> focus;
    std::vector<std::string> say;
  };

  void execute(std::size_t i, Pending& pending, const std::vector<bool>& dashed);
  void check_end(const std::vector<RefereeCall>& calls_this_step);
  bool condition_met(const EndCondition& c, const std::vector<RefereeCall>& calls) const;

  protocol::ServerParams params_;
  Scenario scenario_;
  World world_;
  Referee referee_;
  std::vector<Slot> slots_;  ///< index = player index
  std::vector<Pending> pending_;
  std::array<std::string, 2> team_names_;
  std::set<std::pair<char, int>> had_ball_;
  int time_ = 0;
  std::optional<Outcome> outcome_;
  std::string failure_;
  std::vector<RefereeCall> calls_;
  std::vector<Said> said_;
  std::vector<KickEvent> kick_history_;
  std::vector<RefereeCall> call_history_;
  int auto_kick_off_ = 0;
};

}  // namespace icp::sim
