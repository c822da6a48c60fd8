#pragma once

#include <string>

#include "icp/agent/body_command.hpp"
#include "icp/agent/world_model.hpp"

namespace icp::agent {

/// What an ability decided for one cycle: a command to send now, and
/// whether it goes on, ended well, or failed (with a short reason).
struct AbilityStep {
  enum Status { kRunning, kDone, kFailed };
  Status status = kRunning;
  BodyCommand command;
  std::string reason;  ///< for kFailed: an atom-like word, e.g. "not_kickable"

  static AbilityStep running(BodyCommand c) { return {kRunning, c, {}}; }
  static AbilityStep done(BodyCommand c = BodyCommand{}) { return {kDone, c, {}}; }
  static AbilityStep failed(std::string why) { return {kFailed, BodyCommand{}, std::move(why)}; }
};

/// A skill of the basic agent. step() is called once per server cycle, with
/// the world of that cycle, until it returns kDone or kFailed; the command it
/// returns is sent in that cycle (also with kDone: "send this, then I am done").
class Ability {
 public:
  virtual ~Ability() = default;
  /// The ability's name as used on the blackboard, e.g. "intercept".
  virtual const char* name() const = 0;
  virtual AbilityStep step(const WorldModel& wm) = 0;
};

}  // namespace icp::agent
