#pragma once

#include <optional>
#include <string_view>

/// rcssserver's play modes, with rcssserver's numbering (the `(pm N)` of the
/// game log). Only the modes this server's referee uses are listed.
namespace icp::protocol {

enum class PlayMode : int {
  Null = 0,
  BeforeKickOff = 1,
  TimeOver = 2,
  PlayOn = 3,
  KickOffL = 4,
  KickOffR = 5,
  KickInL = 6,
  KickInR = 7,
  FreeKickL = 8,
  FreeKickR = 9,
  CornerKickL = 10,
  CornerKickR = 11,
  GoalKickL = 12,
  GoalKickR = 13,
  GoalL = 14,
  GoalR = 15,
  DropBall = 16,
  FirstHalfOver = 21,
};

/// The name rcssserver uses (`kick_off_l`, `goal_r`, ...).
std::string_view play_mode_name(PlayMode mode);

/// Inverse of play_mode_name; nullopt for an unknown name.
std::optional<PlayMode> parse_play_mode(std::string_view name);

/// Side letter owning a sided restart: 'l', 'r', or 0 when not sided.
char play_mode_side(PlayMode mode);

/// What rcssserver calls the free kick of side `side` ('l' or 'r') while its
/// goalie holds the caught ball: `goalie_catch_ball_l` (referee call and
/// play mode as players see it).
std::string_view goalie_catch_ball_name(char side);

/// True for the restarts (kick-off, kick-in, corner, goal kick, free kick)
/// that end with the first kick of the side that has it.
bool is_restart(PlayMode mode);

}  // namespace icp::protocol
