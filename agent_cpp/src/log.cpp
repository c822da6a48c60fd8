#include "icp/agent/log.hpp"

namespace icp::agent {

bool Logger::parse_level(const std::string& name, Level& out) {
  if (name == "error")
    out = kError;
  else if (name == "warn")
    out = kWarn;
  else if (name == "info")
    out = kInfo;
  else if (name == "debug")
    out = kDebug;
  else
    return false;
  return true;
}

}  // namespace icp::agent
