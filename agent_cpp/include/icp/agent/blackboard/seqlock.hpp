#pragma once

#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

/// A single-writer sequence lock over a trivially copyable value, usable in
/// shared memory between processes. Readers never block the writer and never
/// see a torn value: they retry while a write is in progress.
namespace icp::agent::bb {

template <class T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T>);
  static_assert(sizeof(T) % sizeof(std::uint64_t) == 0, "pad T to 8 bytes");
  static constexpr std::size_t kWords = sizeof(T) / sizeof(std::uint64_t);

 public:
  /// Only the single writer may call this.
  void write(const T& value) {
    std::uint64_t buf[kWords];
    std::memcpy(buf, &value, sizeof(T));
    const std::uint32_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i)
      std::atomic_ref<std::uint64_t>(words_[i]).store(buf[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  /// One attempt; false if a write overlapped (then `out` is unspecified).
  bool try_read(T& out) const {
    std::uint64_t buf[kWords];
    const std::uint32_t s1 = seq_.load(std::memory_order_acquire);
    if (s1 & 1u) return false;
    for (std::size_t i = 0; i < kWords; ++i)
      buf[i] = std::atomic_ref<std::uint64_t>(const_cast<std::uint64_t&>(words_[i]))
                   .load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    if (seq_.load(std::memory_order_relaxed) != s1) return false;
    std::memcpy(&out, buf, sizeof(T));
    return true;
  }

  /// Retries until a consistent value is read.
  T read() const {
    T out;
    while (!try_read(out)) {
#if defined(__x86_64__)
      __builtin_ia32_pause();
#endif
    }
    return out;
  }

  /// For a new writer taking over from one that died mid-write: makes the
  /// sequence even again so that its writes are seen as writes.
  void repair() {
    const std::uint32_t s = seq_.load(std::memory_order_relaxed);
    if (s & 1u) seq_.store(s + 1, std::memory_order_release);
  }

  /// Number of completed writes times two.
  std::uint32_t sequence() const { return seq_.load(std::memory_order_acquire); }

 private:
  std::atomic<std::uint32_t> seq_{0};
  std::uint32_t pad_ = 0;
  alignas(8) std::uint64_t words_[kWords] = {};
};

}  // namespace icp::agent::bb
