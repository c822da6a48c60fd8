#pragma once

#include <atomic>
#include <cstdint>

/// Process-shared futex wait/wake on a 32-bit atomic in shared memory.
namespace icp::agent::bb {

/// Blocks while `*word == expected`, at most `timeout_ns` nanoseconds.
/// Returns early on a wake, a signal or a spurious wake-up.
void futex_wait(std::atomic<std::uint32_t>& word, std::uint32_t expected, std::int64_t timeout_ns);

/// Wakes every waiter on `word` (in any process).
void futex_wake_all(std::atomic<std::uint32_t>& word);

}  // namespace icp::agent::bb
