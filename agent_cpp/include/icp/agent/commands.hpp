#pragma once

#include <string>

/// Player -> server commands (rcssserver protocol v15+). Powers in
/// [-100, 100], directions and moments in degrees relative to the body,
/// move coordinates in the own team's frame.
namespace icp::agent::cmd {

std::string init(const std::string& team, int version, bool goalie);
std::string kick(double power, double dir);
std::string dash(double power, double dir = 0.0);
std::string turn(double moment);
std::string move(double x, double y);
std::string done();
std::string bye();

}  // namespace icp::agent::cmd
