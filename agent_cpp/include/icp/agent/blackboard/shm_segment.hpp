#pragma once

#include <cstddef>
#include <string>

/// RAII owner of a mapped POSIX shared-memory object.
namespace icp::agent::bb {

class ShmSegment {
 public:
  /// Creates `name` exclusively with mode 0600 and `size` zero bytes;
  /// sets `existed` instead (and returns an empty segment) if it exists.
  static ShmSegment create(const std::string& name, std::size_t size, bool& existed);
  /// Maps an existing object whole (read-write), after checking with fstat
  /// that this user owns it and nobody else may use it (mode 0600 or
  /// stricter): kUntrusted otherwise, naming the owner or the mode.
  static ShmSegment open(const std::string& name);

  ShmSegment() = default;
  ShmSegment(ShmSegment&& other) noexcept;
  ShmSegment& operator=(ShmSegment&& other) noexcept;
  ShmSegment(const ShmSegment&) = delete;
  ShmSegment& operator=(const ShmSegment&) = delete;
  ~ShmSegment();

  void* data() const { return data_; }
  std::size_t size() const { return size_; }
  const std::string& name() const { return name_; }
  explicit operator bool() const { return data_ != nullptr; }

  /// Removes the name (the mapping stays valid).
  void unlink();

 private:
  void reset();
  std::string name_;
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace icp::agent::bb
