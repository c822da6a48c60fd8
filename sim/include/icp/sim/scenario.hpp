#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "icp/protocol/play_mode.hpp"
#include "icp/protocol/server_params.hpp"

/// Scenario files (JSON, documented in docs/SIM.md): the teams, which players
/// are external clients and which are built-in bots, initial positions and
/// velocities, the start play mode, a cycle limit and the end conditions.
namespace icp::sim {

/// A built-in scripted player's behaviour.
struct BotSpec {
  enum class Kind { Stand, GoTo, Intercept, Mark, Block };
  Kind kind = Kind::Stand;
  Eigen::Vector2d target{0.0, 0.0};        ///< goto: the point; block: the point to cover
  char mark_side = 'l';                    ///< mark: the marked player's side
  int mark_unum = 0;                       ///< mark: the marked player's number
  double distance = 2.0;                   ///< mark/block: metres from the marked player / ball
  std::optional<Eigen::Vector2d> kick_to;  ///< intercept: where to kick once it has the ball
  double kick_power = 100.0;
  /// intercept: while an opponent holds a slow ball (< 0.3 m/cycle), stay this
  /// far from the ball on the line to the own goal instead of attacking it.
  std::optional<double> press_distance;
  /// block: `distance` is measured from the point instead of from the ball.
  bool from_point = false;
};

/// One player of a scenario.
struct SlotSpec {
  char side = 'l';
  int unum = 1;
  bool goalie = false;
  bool external = false;  ///< filled by a UDP client, else a bot
  BotSpec bot;
  Eigen::Vector2d pos{0.0, 0.0};
  Eigen::Vector2d vel{0.0, 0.0};
  double body = 0.0;  ///< global body direction, degrees
};

/// A rectangle; absent bounds are open.
struct Region {
  std::optional<double> x_min, x_max, y_min, y_max;
  bool contains(const Eigen::Vector2d& p) const;
};

/// A player reference: side and uniform number.
struct PlayerRef {
  char side = 'l';
  int unum = 0;
};

/// When the scenario ends, and with which outcome name.
struct EndCondition {
  enum class Kind { Goal, Controlled, Intercepted, PlayModeIs };
  Kind kind = Kind::Goal;
  std::string outcome;                      ///< name written to the outcome JSON
  PlayerRef player;                         ///< controlled: who must have the ball
  char team = 'r';                          ///< intercepted: which team must get the ball
  Region region;                            ///< controlled: where the ball must be
  std::optional<PlayerRef> after_touch_by;  ///< only once this player has had the ball
  std::vector<protocol::PlayMode> modes;    ///< play_mode: any of these
  int min_cycle = 0;                        ///< not before this cycle
};

struct Scenario {
  std::string name = "free_play";
  std::string description;
  protocol::PlayMode start_mode = protocol::PlayMode::BeforeKickOff;
  int cycle_limit = 0;  ///< 0: none (the game runs until time_over)
  /// In before_kick_off, the referee gives kick_off_l at this cycle (0: only
  /// the trainer's (start) does).
  int auto_kick_off = 0;
  Eigen::Vector2d ball_pos{0.0, 0.0};
  Eigen::Vector2d ball_vel{0.0, 0.0};
  std::optional<std::string> team_names[2];  ///< left, right; unset: the first client's name
  std::vector<SlotSpec> slots;
  std::vector<EndCondition> end;
  /// Parameter overrides, applied on top of the defaults.
  std::vector<std::pair<std::string, double>> params;
};

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads a scenario; throws ScenarioError naming the file and the problem.
Scenario load_scenario(const std::string& path);
/// Parses scenario JSON text; `origin` names it in errors.
Scenario parse_scenario(const std::string& json_text, const std::string& origin);

/// The scenario without a file: 11 external slots a side (unums 1..11, off
/// the field until moved), before_kick_off, ends at time_over.
Scenario free_play_scenario();

/// Applies `scenario.params` to `params`; throws ScenarioError on an unknown name.
void apply_param_overrides(const Scenario& scenario, protocol::ServerParams& params);

}  // namespace icp::sim
