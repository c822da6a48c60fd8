#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "icp/protocol/server_params.hpp"
#include "icp/sim/player_state.hpp"
#include "icp/sim/rng.hpp"

class b2World;
class b2Body;

/// The physical world: a Box2D world with the ball, the players, the goal
/// posts, the goal nets (goal_depth deep) and a wall around the field plus
/// its margin. It runs rcssserver's
/// motion model: once a cycle the pending accelerations are clamped and added
/// (vel += accel, speed clamped, noise added), Box2D moves every object by its
/// velocity in `physics_steps_per_cycle` sub-steps with zero damping and
/// resolves collisions, then velocities are multiplied by their decay. A ball
/// kicked across its kicker's body passes it unless the move ends in an
/// overlap (rcssserver checks collisions only where a move ends).
/// One Box2D time unit is one cycle, so velocities are metres per cycle.
namespace icp::sim {

class World {
 public:
  World(const protocol::ServerParams& params, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a player; returns its index (stable for the world's lifetime).
  std::size_t add_player(const PlayerState& init);

  std::size_t player_count() const { return players_.size(); }
  PlayerState& player(std::size_t i) { return players_.at(i); }
  const PlayerState& player(std::size_t i) const { return players_.at(i); }
  const std::vector<PlayerState>& players() const { return players_; }
  const BallState& ball() const { return ball_; }
  const protocol::ServerParams& params() const { return params_; }
  Rng& rng() { return rng_; }

  /// Puts the ball at `pos` with velocity `vel` and no pending acceleration.
  void place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel = {0.0, 0.0});
  /// Puts player `i` at `pos`; the velocity is set when given.
  void place_player(std::size_t i, const Eigen::Vector2d& pos,
                    std::optional<Eigen::Vector2d> vel = std::nullopt);
  /// An enabled player takes part in physics; a disabled one is parked.
  void set_enabled(std::size_t i, bool enabled);

  /// Adds a kick's acceleration to the ball (several kicks in a cycle sum up)
  /// and records the kicker as the last player to touch the ball.
  void push_ball(std::size_t kicker, const Eigen::Vector2d& accel);
  /// Adds a dash's acceleration to player `i`.
  void push_player(std::size_t i, const Eigen::Vector2d& accel);

  /// Runs one cycle of motion (see the class comment).
  void step();

  /// Index of the player who last kicked or touched the ball, if any.
  std::optional<std::size_t> last_toucher() const { return last_toucher_; }
  void clear_last_toucher() { last_toucher_.reset(); }
  /// The players the ball ran into (or who ran into it) during the last
  /// step(), first contact first; not a kicker the ball passed through.
  const std::vector<std::size_t>& touched() const { return touched_; }

 private:
  class ContactListener;

  void clamp_and_integrate(Eigen::Vector2d& vel, Eigen::Vector2d& accel, double accel_max,
                           double speed_max, double rand);

  protocol::ServerParams params_;
  Rng rng_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactListener> listener_;
  b2Body* ball_body_ = nullptr;
  std::vector<b2Body*> player_bodies_;
  std::vector<PlayerState> players_;
  BallState ball_;
  std::optional<std::size_t> last_toucher_;
  std::vector<std::size_t> touched_;
  std::optional<std::size_t> kicker_;       ///< who kicked the ball this cycle
  std::optional<std::size_t> ball_passes_;  ///< the kicker the ball passes this step
};

}  // namespace icp::sim
