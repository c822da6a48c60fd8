#include "icp/agent/commands.hpp"

#include <fmt/format.h>

namespace icp::agent::cmd {

std::string init(const std::string& team, int version, bool goalie) {
  return fmt::format("(init {} (version {}){})", team, version, goalie ? " (goalie)" : "");
}
std::string kick(double power, double dir) { return fmt::format("(kick {:.4f} {:.4f})", power, dir); }
std::string dash(double power, double dir) {
  if (dir == 0.0) return fmt::format("(dash {:.4f})", power);
  return fmt::format("(dash {:.4f} {:.4f})", power, dir);
}
std::string turn(double moment) { return fmt::format("(turn {:.4f})", moment); }
std::string move(double x, double y) { return fmt::format("(move {:.4f} {:.4f})", x, y); }
std::string done() { return "(done)"; }
std::string bye() { return "(bye)"; }

}  // namespace icp::agent::cmd
