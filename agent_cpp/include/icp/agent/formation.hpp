#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "icp/agent/geometry.hpp"

namespace icp::agent {

/// A formation file that cannot be used; what() names the file, the key and
/// the reason (`442.json: samples[2].players[4]: x = 60 is off the field`).
struct FormationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A team's home positions (docs/AGENT.md, "Formations"): where each of the
/// 11 players stands before a kick-off, and, in play, where it stands for a
/// ball position, interpolated between the file's samples by inverse-distance
/// weighting. Own frame: own goal at x = -52.5.
class Formation {
 public:
  static constexpr int kPlayers = 11;
  /// Inverse-distance weights 1 / d^kPower.
  static constexpr double kPower = 2.0;
  using Positions = std::array<Vec2, kPlayers>;
  struct Sample {
    Vec2 ball = Vec2::Zero();
    Positions players{};
  };

  /// Reads a formation file; throws FormationError.
  static Formation load(const std::string& path);
  /// Parses formation JSON; `origin` names it in errors (a file name).
  static Formation parse(const std::string& text, const std::string& origin);

  const std::string& name() const { return name_; }
  const std::vector<Sample>& samples() const { return samples_; }
  /// Where player `unum` (1..11) stands before a kick-off.
  Vec2 kick_off_position(int unum) const;
  /// Player `unum`'s home position for the ball at `ball`: sum_i w_i P_i / sum_i w_i
  /// with w_i = 1 / |ball - ball_i|^2, exactly P_i at a sample's ball position.
  Vec2 home(int unum, const Vec2& ball) const;

 private:
  std::string name_;
  Positions kick_off_{};
  std::vector<Sample> samples_;
};

}  // namespace icp::agent
