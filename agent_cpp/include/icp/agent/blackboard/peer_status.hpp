#pragma once

#include <cstdint>

namespace icp::agent::bb {

/// What one side knows about the other side.
enum class PeerState {
  kAttached,  ///< holds its liveness mutex
  kAbsent,    ///< never attached, or detached cleanly
  kDied,      ///< died while attached (the kernel released its robust mutex)
};

const char* to_string(PeerState state);

struct PeerStatus {
  PeerState state = PeerState::kAbsent;
  std::uint32_t generation = 0;  ///< the peer's generation counter
  std::int32_t pid = 0;
};

}  // namespace icp::agent::bb
