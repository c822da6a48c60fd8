#pragma once

#include <string>

#include "icp/sim/game.hpp"

/// The server's messages to players and trainers that are built from the
/// game, as protocol::ServerMessage values printed in rcssserver's formats
/// for protocol version 15 and up. Coordinates are global (the left team's
/// goal at x = -52.5), as rcssserver sends them.
namespace icp::sim {

/// `(hear TIME DIR our UNUM "MSG")` or `(hear TIME DIR opp "MSG")`.
std::string format_hear_player(int time, double dir, bool teammate, int unum,
                               const std::string& message);
/// `(sense_body TIME (view_mode ...) (stamina ...) (speed ...) (head_angle ...) counts ...)`
/// `version` is the client's protocol (15..19): v18+ adds rcssserver 18's
/// change_focus count and focus point.
std::string format_sense_body(int time, const PlayerState& self, double version = 15.0);
/// `(fullstate TIME (pmode ...) (vmode ...) (count ...) (arm ...) (score ...) ((b) ...) ((p ...)
/// ...) ...)`
std::string format_fullstate(const Game& game, std::size_t self, double version = 15.0);
/// `(score TIME OURS THEIRS)`
std::string format_score(const Game& game, char side);
/// Trainer's `(ok look TIME ((g l) x y) ((g r) x y) ((b) x y vx vy) ((p "TEAM" UNUM [goalie]) ...)
/// ...)`
std::string format_look(const Game& game);
/// rcssserver's `(see_global TIME ...)`: the objects of a look, sent every cycle to a
/// trainer that said `(eye on)`.
std::string format_see_global(const Game& game);
/// The rcssserver play mode string as players see it (goalie_catch_ball_l
/// while a goalie holds the ball).
std::string play_mode_string(const Game& game);

}  // namespace icp::sim
