#pragma once

#include <pthread.h>

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "icp/agent/blackboard/seqlock.hpp"
#include "icp/protocol/server_params.hpp"
#include "icp/agent/blackboard/spsc_queue.hpp"

/// The blackboard segment: one POSIX shared-memory object per player,
/// created by the basic agent (the body) and opened by the Prolog controller.
/// Every struct here is standard-layout and trivially copyable except the
/// atomics and mutexes, which both sides initialise only through the body.
namespace icp::agent::bb {

/// "ICPBBRD1" read as a little-endian 64-bit integer.
inline constexpr std::uint64_t kMagic = 0x3144524242504349ULL;
/// Bumped whenever any struct of this file changes.
inline constexpr std::uint32_t kLayoutVersion = 5;

inline constexpr std::uint32_t kMaxPlayers = 22;
inline constexpr std::uint32_t kCommandCapacity = 64;  ///< power of two
inline constexpr std::uint32_t kEventCapacity = 256;   ///< power of two
inline constexpr std::size_t kNameLen = 32;            ///< ability / play mode names
inline constexpr std::size_t kReasonLen = 64;          ///< failure reasons
inline constexpr std::size_t kAtomLen = 24;            ///< atom parameters
inline constexpr std::uint32_t kMaxParams = 6;
inline constexpr std::uint32_t kMaxAbilities = 48;  ///< rows of the ability table

/// One player in the world snapshot. Positions in metres and velocities in
/// metres per cycle, in the own team's frame (own goal at x = -52.5);
/// directions in degrees in that frame.
struct PlayerSlot {
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0, neck = 0;
  double stamina = 0, effort = 1;
  std::int32_t unum = 0;
  std::int32_t own_team = 0;  ///< 1 teammate (or self), 0 opponent
  std::int32_t goalie = 0;
  std::int32_t kickable = 0;  ///< the ball is within this player's kickable distance
  std::int32_t ball_owner = 0;
  std::int32_t kicked = 0;  ///< kicked the ball in the last cycle
};

/// The server's parameters the controller's models use, as the body
/// received them in `(server_param ...)`: a scenario that changes the
/// server's physics changes the projection with it.
struct ModelParams {
  double ball_decay = 0, player_decay = 0;
  double ball_size = 0, player_size = 0, kickable_margin = 0;
  double ball_speed_max = 0, ball_accel_max = 0, kick_power_rate = 0, max_power = 0;
  double player_speed_max = 0, player_accel_max = 0, dash_power_rate = 0, max_dash_power = 0;
  double catchable_area_l = 0;
  double pitch_length = 0, pitch_width = 0, goal_width = 0;
};

/// One field of ModelParams: its rcssserver name, where it is in
/// ModelParams and in the server's parameters.
struct ModelParamField {
  const char* name;
  double ModelParams::*model;
  double protocol::ServerParams::*server;
};

inline constexpr ModelParamField kModelParamFields[] = {
    {"ball_decay", &ModelParams::ball_decay, &protocol::ServerParams::ball_decay},
    {"player_decay", &ModelParams::player_decay, &protocol::ServerParams::player_decay},
    {"ball_size", &ModelParams::ball_size, &protocol::ServerParams::ball_size},
    {"player_size", &ModelParams::player_size, &protocol::ServerParams::player_size},
    {"kickable_margin", &ModelParams::kickable_margin, &protocol::ServerParams::kickable_margin},
    {"ball_speed_max", &ModelParams::ball_speed_max, &protocol::ServerParams::ball_speed_max},
    {"ball_accel_max", &ModelParams::ball_accel_max, &protocol::ServerParams::ball_accel_max},
    {"kick_power_rate", &ModelParams::kick_power_rate, &protocol::ServerParams::kick_power_rate},
    {"max_power", &ModelParams::max_power, &protocol::ServerParams::max_power},
    {"player_speed_max", &ModelParams::player_speed_max, &protocol::ServerParams::player_speed_max},
    {"player_accel_max", &ModelParams::player_accel_max, &protocol::ServerParams::player_accel_max},
    {"dash_power_rate", &ModelParams::dash_power_rate, &protocol::ServerParams::dash_power_rate},
    {"max_dash_power", &ModelParams::max_dash_power, &protocol::ServerParams::max_dash_power},
    {"catchable_area_l", &ModelParams::catchable_area_l, &protocol::ServerParams::catchable_area_l},
    {"pitch_length", &ModelParams::pitch_length, &protocol::ServerParams::pitch_length},
    {"pitch_width", &ModelParams::pitch_width, &protocol::ServerParams::pitch_width},
    {"goal_width", &ModelParams::goal_width, &protocol::ServerParams::goal_width},
};

/// The model parameters of the server's parameters sp.
constexpr ModelParams model_params(const protocol::ServerParams& sp) {
  ModelParams m;
  for (const auto& f : kModelParamFields) m.*f.model = sp.*f.server;
  return m;
}

/// The world model as the body published it for one server cycle.
struct WorldSnapshot {
  std::int64_t cycle = -1;  ///< -1 until the first full state
  std::int32_t side = 0;    ///< 1 left, -1 right, 0 unknown
  std::int32_t unum = 0;    ///< own uniform number
  std::int32_t score_own = 0, score_opp = 0;
  char playmode[kNameLen] = {};  ///< rcssserver name, `_l`/`_r` made `_own`/`_opp`
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  ModelParams params = model_params(protocol::ServerParams{});  ///< the server's, for the models
  std::int32_t ball_valid = 0;
  std::int32_t num_players = 0;
  std::int32_t self_index = -1;  ///< index of self in players, -1 if not seen
  std::int32_t last_kicker = 0;  ///< unum > 0 teammate, -unum opponent, 0 none
  PlayerSlot players[kMaxPlayers] = {};
};

/// A typed ability parameter.
struct Param {
  enum Kind : std::int32_t { kNone = 0, kInt = 1, kFloat = 2, kPoint = 3, kAtom = 4 };
  std::int32_t kind = kNone;
  std::int32_t pad = 0;
  double x = 0;  ///< the number, or the point's x
  double y = 0;  ///< the point's y
  char atom[kAtomLen] = {};
};

/// The type of a declared ability parameter: what the controller must send.
enum class ParamType : std::int32_t { kNone = 0, kNumber = 1, kPoint = 2, kAtom = 3 };

/// One row of the body's ability table: an ability name with one parameter
/// signature (an ability with optional parameters has a row per signature)
/// and how it ends, a word such as "sent" or "ball_away".
struct AbilityDecl {
  char name[kNameLen] = {};
  std::uint32_t num_params = 0;
  ParamType types[kMaxParams] = {};
  char ends[kNameLen] = {};
};

/// The abilities the body executes, written by the body before the segment
/// is marked ready, so that a controller can check its own at attach time.
struct AbilityTable {
  std::atomic<std::uint32_t> count;  ///< rows valid; stored after the rows
  AbilityDecl rows[kMaxAbilities];
};

/// Prolog -> body: start an ability. A new command preempts the running one.
struct Command {
  std::uint64_t id = 0;
  std::uint32_t controller_generation = 0;  ///< commands of an older controller are dropped
  std::uint32_t num_params = 0;
  char ability[kNameLen] = {};
  Param params[kMaxParams] = {};
};

/// Body -> Prolog.
struct Event {
  enum Kind : std::uint32_t {
    kNone = 0,
    kStarted = 1,       ///< ability `id` started
    kDone = 2,          ///< ability `id` ended successfully
    kFailed = 3,        ///< ability `id` failed with `reason`
    kPlaymode = 4,      ///< play mode changed to `text`
    kPassReceived = 5,  ///< teammate `player` controls a ball passed by a teammate
    kBallKicked = 6,    ///< `player` kicked the ball
    kCycle = 7,         ///< the world snapshot of `cycle` was published
  };
  std::uint64_t id = 0;
  std::int64_t cycle = 0;
  std::uint32_t kind = kNone;
  std::int32_t player = 0;  ///< unum > 0 teammate, -unum opponent
  char text[kNameLen] = {};
  char reason[kReasonLen] = {};
};

/// Fixed fields at offset 0 of every segment, checked by the opener.
struct Header {
  std::uint64_t magic = 0;  ///< written last by the creator
  std::uint32_t layout_version = 0;
  std::uint32_t header_size = 0;
  std::uint64_t segment_size = 0;
  std::uint32_t world_size = 0;
  std::uint32_t command_size = 0;
  std::uint32_t event_size = 0;
  std::uint32_t command_capacity = 0;
  std::uint32_t event_capacity = 0;
  std::uint32_t pad = 0;
};

/// Body state as seen in the liveness block.
enum class BodyState : std::uint32_t { kStarting = 0, kRunning = 1, kExited = 2 };

/// Liveness: each side holds its robust, process-shared mutex while it is
/// attached, so the kernel hands the other side EOWNERDEAD when it dies.
struct Liveness {
  pthread_mutex_t body_mutex;
  pthread_mutex_t controller_mutex;
  std::atomic<std::uint32_t> body_generation;        ///< +1 at every body (re)start
  std::atomic<std::uint32_t> controller_generation;  ///< +1 at every controller open
  std::atomic<std::int32_t> body_pid;
  std::atomic<std::int32_t> controller_pid;
  std::atomic<std::uint32_t> body_state;
  /// The controller's last report (`ControllerBlackboard::report_ready`): the
  /// number of events it had taken and dealt with. Synchronous lockstep: the
  /// body ends a cycle when this reaches the events it has pushed (a futex word).
  std::atomic<std::uint32_t> controller_ready;
};

struct alignas(64) Segment {
  Header header;
  alignas(64) Liveness live;
  alignas(64) Seqlock<WorldSnapshot> world;
  alignas(64) SpscQueue<Command, kCommandCapacity> commands;
  alignas(64) SpscQueue<Event, kEventCapacity> events;
  alignas(64) AbilityTable abilities;
};

/// The header a body of this build writes.
Header expected_header();

}  // namespace icp::agent::bb
