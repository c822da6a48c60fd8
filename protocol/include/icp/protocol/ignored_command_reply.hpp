#pragma once

#include <string>

#include "icp/protocol/player_command.hpp"

namespace icp::protocol {

/// What rcssserver answers to a command this server accepts without effect
/// (player.cpp: `(ok synch_see)`, `(ok gaussian_see)`, `(ok clang (ver MIN
/// MAX))`, and `(warning compression_unsupported)` as a server without zlib
/// says, since nothing here is compressed); empty where rcssserver is silent
/// (attentionto, pointto, ear, change_focus).
std::string rcssserver_reply(const IgnoredCmd& command);

}  // namespace icp::protocol
