#pragma once

#include <stdexcept>
#include <string>

namespace icp::agent::bb {

/// Why a blackboard could not be created or opened.
enum class ErrorKind {
  kSystem,           ///< a system call failed (errno text in the message)
  kNotFound,         ///< no segment of that name
  kNotABlackboard,   ///< wrong magic or too small
  kNotReady,         ///< the body is still initialising it
  kVersionMismatch,  ///< layout version or sizes differ between the two sides
  kBusy,             ///< another body or controller is attached
  kUntrusted,        ///< owned by another user, or others may write it
  kCorrupt,          ///< overwritten at run time: header, indices or sequence not ours
};

class BlackboardError : public std::runtime_error {
 public:
  BlackboardError(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace icp::agent::bb
