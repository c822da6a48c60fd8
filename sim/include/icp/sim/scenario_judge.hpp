#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "icp/protocol/look_reply.hpp"
#include "icp/sim/scenario.hpp"

/// A scenario's end conditions judged from outside a server: from what a
/// trainer sees (`see_global` each cycle) and hears (the referee), so that a
/// scenario set up on another server (rcssserver, by `icp_trainer`) ends as
/// this server's Game would end it.
namespace icp::sim {

class ScenarioJudge {
 public:
  /// `left`, `right`: the team names as they appear in see_global.
  ScenarioJudge(const Scenario& scenario, std::string left, std::string right,
                double kickable_distance);

  /// The referee's call `message` (a play mode, `goal_l_N`, ...).
  void heard(const std::string& message);
  /// One cycle seen, `cycle` counted from the scenario's start; the outcome
  /// once an end condition (or the cycle limit) is met.
  std::optional<std::string> seen(const protocol::LookReply& look, int cycle);

 private:
  const Scenario& scenario_;
  std::string names_[2];
  double kickable_;
  std::optional<protocol::PlayMode> mode_;
  std::optional<char> goal_;
  std::map<std::pair<char, int>, bool> touched_;
};

}  // namespace icp::sim
