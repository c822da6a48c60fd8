#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "icp/agent/geometry.hpp"
#include "icp/agent/sexp.hpp"

/// Parsed server -> player messages (rcssserver protocol v15+ with full state).
/// Coordinates are as the server sends them (absolute, left team's frame).
namespace icp::agent::msg {

struct Init {
  char side = 'l';  ///< 'l' or 'r'
  int unum = 0;
  std::string playmode;
};

struct FullStatePlayer {
  char side = 'l';
  int unum = 0;
  bool goalie = false;
  Vec2 pos = Vec2::Zero(), vel = Vec2::Zero();
  double body = 0, neck = 0;  ///< degrees, absolute
  double stamina = 8000, effort = 1;
  bool kicked = false;   ///< `k` flag: kicked the ball in the last cycle
  bool tackling = false;
};

struct FullState {
  int time = 0;
  std::string playmode;  ///< as sent (`kick_off_l`, ...)
  int score_own = 0;  ///< the server sends the receiver's own score first (v8+)
  int score_opp = 0;
  Vec2 ball_pos = Vec2::Zero(), ball_vel = Vec2::Zero();
  std::vector<FullStatePlayer> players;
};

struct Think {};
struct ServerParam { Sexp body; };
struct HearReferee { int time = 0; std::string message; };
struct Error { std::string what; };
/// Anything else (sense_body, see, player_param, player_type, hear from players, ok ...).
struct Other { std::string head; };

using Message = std::variant<Init, FullState, Think, ServerParam, HearReferee, Error, Other>;

/// Parses one datagram; std::nullopt with `error` set if it is not an S-expression
/// or a known message is malformed.
std::optional<Message> parse(std::string_view text, std::string* error = nullptr);

}  // namespace icp::agent::msg
