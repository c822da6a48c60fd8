#pragma once

#include <pthread.h>

#include <cstdint>

/// Process-shared robust mutexes used as liveness tokens (internal).
namespace icp::agent::bb::detail {

void init_robust(pthread_mutex_t& m);

enum class LockResult { kLocked, kPreviousOwnerDied, kTimeout };
/// Locks, waiting at most `timeout_ms`; repairs a mutex whose owner died.
LockResult lock_for(pthread_mutex_t& m, int timeout_ms);

enum class ProbeResult { kHeld, kFree, kOwnerDied };
/// Non-blocking: is someone holding `m`? Leaves it unlocked (and consistent).
ProbeResult probe(pthread_mutex_t& m);

}  // namespace icp::agent::bb::detail
