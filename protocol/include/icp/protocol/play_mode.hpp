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
  OffsideL = 17,  ///< the left team was offside (free kick right after the pause)
  OffsideR = 18,
  FirstHalfOver = 21,
  FoulChargeL = 24,  ///< a left player fouled (free kick right after the pause)
  FoulChargeR = 25,
  BackPassL = 32,  ///< the left goalie caught a teammate's kick
  BackPassR = 33,
  FreeKickFaultL = 34,  ///< the left restart's kicker touched the ball again
  FreeKickFaultR = 35,
  CatchFaultL = 36,  ///< the left goalie caught outside its penalty area
  CatchFaultR = 37,
  IndFreeKickL = 38,  ///< indirect free kick: no goal before another player touches
  IndFreeKickR = 39,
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

/// True for the restarts (kick-off, kick-in, corner, goal kick, free kick,
/// indirect free kick) that end with the first kick of the side that has it.
bool is_restart(PlayMode mode);

/// rcssserver's pauses after an infringement (offside, foul_charge,
/// back_pass, free_kick_fault, catch_fault): nobody kicks, and after a wait
/// the other side gets its free kick. Returns the side that offended ('l' or
/// 'r'), 0 for any other mode.
char offence_side(PlayMode mode);

}  // namespace icp::protocol
