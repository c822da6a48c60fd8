#include "robust_mutex.hpp"

#include <cerrno>
#include <ctime>
#include <string>

#include "icp/agent/blackboard/error.hpp"

namespace icp::agent::bb::detail {

void init_robust(pthread_mutex_t& m) {
  pthread_mutexattr_t attr;
  pthread_mutexattr_init(&attr);
  pthread_mutexattr_setpshared(&attr, PTHREAD_PROCESS_SHARED);
  pthread_mutexattr_setrobust(&attr, PTHREAD_MUTEX_ROBUST);
  // Error checking: a thread locking it again gets EDEADLK instead of hanging.
  pthread_mutexattr_settype(&attr, PTHREAD_MUTEX_ERRORCHECK);
  const int rc = pthread_mutex_init(&m, &attr);
  pthread_mutexattr_destroy(&attr);
  if (rc != 0)
    throw BlackboardError(ErrorKind::kSystem, "pthread_mutex_init failed: " + std::to_string(rc));
}

LockResult lock_for(pthread_mutex_t& m, int timeout_ms) {
  timespec deadline{};
  clock_gettime(CLOCK_REALTIME, &deadline);
  deadline.tv_sec += timeout_ms / 1000;
  deadline.tv_nsec += static_cast<long>(timeout_ms % 1000) * 1'000'000;
  if (deadline.tv_nsec >= 1'000'000'000) {
    deadline.tv_sec += 1;
    deadline.tv_nsec -= 1'000'000'000;
  }
  const int rc = pthread_mutex_timedlock(&m, &deadline);
  if (rc == 0 || rc == EDEADLK)
    return LockResult::kLocked;  // EDEADLK: this thread holds it already
  if (rc == EOWNERDEAD) {
    pthread_mutex_consistent(&m);
    return LockResult::kPreviousOwnerDied;
  }
  if (rc == ETIMEDOUT) return LockResult::kTimeout;
  throw BlackboardError(ErrorKind::kSystem,
                        "pthread_mutex_timedlock failed: " + std::to_string(rc));
}

ProbeResult probe(pthread_mutex_t& m) {
  const int rc = pthread_mutex_trylock(&m);
  if (rc == EBUSY || rc == EDEADLK) return ProbeResult::kHeld;  // EDEADLK: held by this thread
  if (rc == 0) {
    pthread_mutex_unlock(&m);
    return ProbeResult::kFree;
  }
  if (rc == EOWNERDEAD) {
    pthread_mutex_consistent(&m);
    pthread_mutex_unlock(&m);
    return ProbeResult::kOwnerDied;
  }
  // ENOTRECOVERABLE or worse: nobody can hold it any more.
  return ProbeResult::kOwnerDied;
}

PeerState peer_state(pthread_mutex_t& m, bool left_cleanly) {
  switch (probe(m)) {
    case ProbeResult::kHeld:
      return PeerState::kAttached;
    case ProbeResult::kOwnerDied:
      return PeerState::kDied;
    case ProbeResult::kFree:
      break;
  }
  return left_cleanly ? PeerState::kAbsent : PeerState::kDied;
}

}  // namespace icp::agent::bb::detail
