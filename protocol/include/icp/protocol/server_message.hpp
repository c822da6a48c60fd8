#pragma once

#include <string>
#include <variant>

#include "icp/protocol/full_state.hpp"
#include "icp/protocol/look_reply.hpp"
#include "icp/protocol/see_message.hpp"
#include "icp/protocol/sense_body.hpp"
#include "icp/protocol/sexp.hpp"

/// The server's messages to a player that both sides know, as values.
/// Whoever reads them visits ServerMessage with one overload per alternative.
namespace icp::protocol {

/// `(init SIDE UNUM PLAYMODE)`: the answer to (init ...).
struct InitReply {
  char side = 'l';
  int unum = 0;
  std::string play_mode;
  bool operator==(const InitReply&) const = default;
};
/// `(init ok)`: the answer to a trainer's (init ...).
struct TrainerInitReply {
  bool operator==(const TrainerInitReply&) const = default;
};
/// `(reconnect SIDE PLAYMODE)`: the answer to (reconnect ...).
struct ReconnectReply {
  char side = 'l';
  std::string play_mode;
  bool operator==(const ReconnectReply&) const = default;
};
/// `(think)`: synchronous mode, the server waits for (done).
struct Think {
  bool operator==(const Think&) const = default;
};
/// `(server_param (name value)...)`; protocol::apply_server_param reads it.
struct ServerParamMessage {
  SExp form;
  bool operator==(const ServerParamMessage&) const = default;
};
/// `(hear TIME referee MESSAGE)`
struct HearReferee {
  int time = 0;
  std::string message;
  /// rcssserver tells a trainer `(hear referee T MSG)` (name before time,
  /// serializercoachstdv1.cpp), a player `(hear T referee MSG)`.
  bool trainer_form = false;
  bool operator==(const HearReferee&) const = default;
};
/// `(hear TIME DIR our UNUM "MSG")` or `(hear TIME DIR opp "MSG")`: a player
/// said MSG; DIR in degrees relative to the head.
struct HearPlayer {
  int time = 0;
  int dir = 0;
  bool teammate = false;
  int unum = 0;  ///< teammates only
  std::string message;
  bool operator==(const HearPlayer&) const = default;
};
/// `(score TIME OURS THEIRS)`: the answer to (score).
struct ScoreMessage {
  int time = 0;
  int own = 0, opp = 0;
  bool operator==(const ScoreMessage&) const = default;
};
/// `(error WORD)`
struct ErrorMessage {
  std::string word;
  bool operator==(const ErrorMessage&) const = default;
};
/// `(ok move)`, `(ok change_mode)`, `(ok start)`, `(ok recover)`: the
/// trainer's command was done.
struct OkReply {
  enum class Command { Move, ChangeMode, Start, Recover };
  Command command = Command::Move;
  bool operator==(const OkReply&) const = default;
};
/// `(ok ear on|off)`, `(ok eye on|off)`: the trainer's sense was switched.
struct OkSwitchReply {
  enum class Sense { Ear, Eye };
  Sense sense = Sense::Ear;
  bool on = false;
  bool operator==(const OkSwitchReply&) const = default;
};
/// A well-formed message of another kind (player_param, player_type, ...): only its head is kept.
struct OtherMessage {
  std::string head;
  bool operator==(const OtherMessage&) const = default;
};

using ServerMessage =
    std::variant<InitReply, ReconnectReply, FullState, SenseBody, Think, ServerParamMessage,
                 HearReferee, HearPlayer, ScoreMessage, ErrorMessage, SeeMessage, OkReply,
                 OkSwitchReply, LookReply, TrainerInitReply, OtherMessage>;

}  // namespace icp::protocol
