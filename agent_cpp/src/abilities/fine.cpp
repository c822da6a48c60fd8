#include "icp/agent/abilities/fine.hpp"

namespace icp::agent {

AbilityStep Kick::step(const WorldModel& wm) {
  if (!wm.self_kickable()) return AbilityStep::failed("not_kickable");
  return AbilityStep::done(protocol::KickCmd{power_, dir_});
}

}  // namespace icp::agent
