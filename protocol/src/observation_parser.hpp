#pragma once

#include <optional>
#include <string>

#include "icp/protocol/server_message.hpp"
#include "icp/protocol/sexp.hpp"

/// Parsers of the observation messages, `(see ...)` and the trainer's
/// `(ok ...)` replies (look among them), for parse_server_message.
namespace icp::protocol::detail {

/// `s` is a `(see ...)` form.
std::optional<ServerMessage> parse_see(const SExp& s, std::string* error);

/// `s` is an `(ok look ...)` or a `(see_global ...)` form: LookReply.
std::optional<ServerMessage> parse_look(const SExp& s, std::string* error);

/// `s` is an `(ok ...)` form: OkReply, OkSwitchReply or LookReply.
std::optional<ServerMessage> parse_ok(const SExp& s, std::string* error);

}  // namespace icp::protocol::detail
