#pragma once

#include <pthread.h>

#include <cstdint>

#include "icp/agent/blackboard/peer_status.hpp"

/// Process-shared robust mutexes used as liveness tokens (internal).
namespace icp::agent::bb::detail {

void init_robust(pthread_mutex_t& m);

enum class LockResult { kLocked, kPreviousOwnerDied, kTimeout };
/// Locks, waiting at most `timeout_ms`; repairs a mutex whose owner died.
LockResult lock_for(pthread_mutex_t& m, int timeout_ms);

enum class ProbeResult { kHeld, kFree, kOwnerDied };
/// Non-blocking: is someone holding `m`? Leaves it unlocked (and consistent).
ProbeResult probe(pthread_mutex_t& m);

/// A peer's state from its liveness mutex `m`: attached while it holds it,
/// died if it died holding it; a free mutex means absent when the peer
/// left cleanly (`left_cleanly`, known from its own record), else died.
PeerState peer_state(pthread_mutex_t& m, bool left_cleanly);

}  // namespace icp::agent::bb::detail
