#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "icp/agent/blackboard/futex.hpp"

/// A bounded single-producer single-consumer ring in shared memory. A full
/// ring refuses the element and counts it in overflows(), which the consumer
/// can read; the consumer can block on it with a timeout (futex).
namespace icp::agent::bb {

template <class T, std::uint32_t N>
class SpscQueue {
  static_assert(std::is_trivially_copyable_v<T>);
  static_assert((N & (N - 1)) == 0, "capacity must be a power of two");

 public:
  static constexpr std::uint32_t capacity() { return N; }

  /// Producer: appends `value`; false (and overflows()+1) when full.
  bool push(const T& value) {
    const std::uint32_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) >= N) {
      overflows_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[h % N] = value;
    head_.store(h + 1, std::memory_order_seq_cst);
    if (waiters_.load(std::memory_order_seq_cst) != 0) futex_wake_all(head_);
    return true;
  }

  /// Producer: appends `values[0..n)` at once, so that the consumer sees all
  /// of them or none; what does not fit is refused (and counted). Returns
  /// how many were appended.
  std::uint32_t push_all(const T* values, std::uint32_t n) {
    const std::uint32_t h = head_.load(std::memory_order_relaxed);
    const std::uint32_t room = N - (h - tail_.load(std::memory_order_acquire));
    const std::uint32_t k = n < room ? n : room;
    for (std::uint32_t i = 0; i < k; ++i) slots_[(h + i) % N] = values[i];
    if (k < n) overflows_.fetch_add(n - k, std::memory_order_relaxed);
    if (k == 0) return 0;
    head_.store(h + k, std::memory_order_seq_cst);
    if (waiters_.load(std::memory_order_seq_cst) != 0) futex_wake_all(head_);
    return k;
  }

  /// Consumer: removes the oldest element.
  std::optional<T> pop() {
    const std::uint32_t t = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == t) return std::nullopt;
    T value = slots_[t % N];
    tail_.store(t + 1, std::memory_order_release);
    return value;
  }

  /// Consumer: blocks at most `timeout_ns` while the ring is empty; true if
  /// an element is available on return.
  bool wait(std::int64_t timeout_ns) {
    const std::uint32_t t = tail_.load(std::memory_order_relaxed);
    waiters_.fetch_add(1, std::memory_order_seq_cst);
    const std::uint32_t h = head_.load(std::memory_order_seq_cst);
    if (h == t && timeout_ns > 0) futex_wait(head_, h, timeout_ns);
    waiters_.fetch_sub(1, std::memory_order_seq_cst);
    return head_.load(std::memory_order_acquire) != t;
  }

  /// Wakes a blocked consumer without adding anything (it re-checks its peer).
  void wake_consumer() { futex_wake_all(head_); }

  /// Consumer: drops everything pending.
  void clear() { tail_.store(head_.load(std::memory_order_acquire), std::memory_order_release); }

  /// Elements pushed and popped since creation (wrapping counters).
  std::uint32_t pushed() const { return head_.load(std::memory_order_acquire); }
  std::uint32_t popped() const { return tail_.load(std::memory_order_acquire); }

  std::uint32_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  /// Consumers blocked in wait() right now.
  std::uint32_t waiters() const { return waiters_.load(std::memory_order_seq_cst); }
  /// Elements refused because the ring was full, since creation.
  std::uint32_t overflows() const { return overflows_.load(std::memory_order_relaxed); }

 private:
  alignas(64) std::atomic<std::uint32_t> head_{0};  ///< written by the producer
  std::atomic<std::uint32_t> waiters_{0};
  alignas(64) std::atomic<std::uint32_t> tail_{0};  ///< written by the consumer
  alignas(64) std::atomic<std::uint32_t> overflows_{0};
  alignas(64) T slots_[N];
};

}  // namespace icp::agent::bb
