#pragma once
// A small game for the rules' tests: every player an external slot claimed
// at once (left team "L", right team "R"), commands given per player, the
// referee's calls collected.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "icp/sim/game.hpp"

namespace icp::sim::test_support {

struct Spot {
  char side = 'l';
  int unum = 1;
  double x = 0.0;
  double y = 0.0;
  double body = 0.0;
  bool goalie = false;
};

inline protocol::ServerParams exact_params() {
  protocol::ServerParams p;
  p.noise = false;
  return p;
}

inline std::string match_json(const std::vector<Spot>& spots, const Eigen::Vector2d& ball,
                              const Eigen::Vector2d& vel, const std::string& mode) {
  std::string teams[2];
  for (const Spot& s : spots) {
    std::string& t = teams[s.side == 'l' ? 0 : 1];
    if (!t.empty()) t += ",";
    t += "{\"unum\": " + std::to_string(s.unum) + ", \"goalie\": " +
         (s.goalie ? "true" : "false") + ", \"control\": \"external\", \"pos\": [" +
         std::to_string(s.x) + ", " + std::to_string(s.y) + "], \"body\": " +
         std::to_string(s.body) + "}";
  }
  return "{\"play_mode\": \"" + mode + "\", \"ball\": {\"pos\": [" + std::to_string(ball.x()) +
         ", " + std::to_string(ball.y()) + "], \"vel\": [" + std::to_string(vel.x()) + ", " +
         std::to_string(vel.y()) + "]}, \"teams\": {\"left\": {\"name\": \"L\", \"players\": [" +
         teams[0] + "]}, \"right\": {\"name\": \"R\", \"players\": [" + teams[1] + "]}}}";
}

class Match {
 public:
  Match(const std::vector<Spot>& spots, const Eigen::Vector2d& ball,
        protocol::ServerParams params = exact_params(), const std::string& mode = "play_on",
        const Eigen::Vector2d& vel = Eigen::Vector2d::Zero(), std::uint64_t seed = 1)
      : game(params, parse_scenario(match_json(spots, ball, vel, mode), "rules"), seed) {
    for (const Spot& s : spots) game.claim(s.side == 'l' ? "L" : "R", s.goalie);
  }

  std::size_t operator()(char side, int unum) const { return *game.find_player(side, unum); }
  PlayerState& player(char side, int unum) { return game.world().player((*this)(side, unum)); }
  void submit(char side, int unum, const protocol::PlayerCommand& c) {
    game.submit((*this)(side, unum), c);
  }
  /// Runs `n` cycles, collecting the referee's calls.
  void step(int n = 1) {
    for (int k = 0; k < n; ++k) {
      game.step();
      for (auto& c : game.take_calls()) calls.push_back(c);
    }
  }
  std::vector<protocol::PlayMode> modes() const {
    std::vector<protocol::PlayMode> out;
    for (const auto& c : calls) out.push_back(c.mode);
    return out;
  }
  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const auto& c : calls) out.push_back(c.message);
    return out;
  }
  const Eigen::Vector2d& ball() const { return game.world().ball().pos; }

  Game game;
  std::vector<RefereeCall> calls;
};

}  // namespace icp::sim::test_support
