#pragma once

// The foreign library's open handles, so that Prolog's halt can close them
// before its own teardown, and so that the teardown never closes one twice
// or one that halt is closing (SWI-Prolog's atom GC runs in its own thread,
// and at halt the remaining blobs are released after the halt hooks).
#include <mutex>
#include <set>
#include <utility>

namespace icp::agent::prolog {

template <class Handle>
class OpenHandles {
 public:
  void add(Handle* h) {
    const std::lock_guard lock(mutex_);
    handles_.insert(h);
  }
  /// Takes `h` out for its release: true when the caller may close and free
  /// it; false once halt has begun (halt closes what is open, and whatever
  /// is released after it is left alone: the process is going).
  bool take_for_release(Handle* h) {
    const std::lock_guard lock(mutex_);
    if (halting_) return false;
    handles_.erase(h);
    return true;
  }
  /// Forgets `h` (closed by its owner); harmless when it is not there.
  void remove(Handle* h) {
    const std::lock_guard lock(mutex_);
    handles_.erase(h);
  }
  /// Marks halt as begun and hands over every handle still open.
  std::set<Handle*> take_all_for_halt() {
    const std::lock_guard lock(mutex_);
    halting_ = true;
    return std::exchange(handles_, {});
  }
  bool halting() const {
    const std::lock_guard lock(mutex_);
    return halting_;
  }

 private:
  mutable std::mutex mutex_;
  std::set<Handle*> handles_;
  bool halting_ = false;
};

}  // namespace icp::agent::prolog
