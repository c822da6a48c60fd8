#include "icp/sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace icp::sim {
namespace {

/// What a Box2D body stands for, kept in its user data.
constexpr std::uintptr_t kBallTag = 1;
constexpr std::uintptr_t kPlayerTagBase = 1000;
/// Fixture user data of the goal nets: they absorb the ball (no bounce).
constexpr std::uintptr_t kNetTag = 2;

b2Vec2 to_b2(const Eigen::Vector2d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}

/// A frictionless disc of the given radius (m) and mass (kg) on `body`.
void add_disc(b2Body* body, double radius, double mass, float restitution) {
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(radius);
  b2FixtureDef fix;
  fix.shape = &shape;
  fix.density = static_cast<float>(mass / (std::numbers::pi * radius * radius));
  fix.restitution = restitution;
  fix.friction = 0.0f;
  body->CreateFixture(&fix);
}

}  // namespace

/// Records which player last touched the ball, and lets a kicked ball pass
/// its kicker (see World::step).
class World::ContactListener : public b2ContactListener {
 public:
  ContactListener(std::optional<std::size_t>& last, const std::optional<std::size_t>& passes,
                  std::vector<std::size_t>& touched)
      : last_(last), passes_(passes), touched_(touched) {}
  void BeginContact(b2Contact* contact) override {
    const auto a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
    const auto b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
    std::optional<std::size_t> player;
    if (a == kBallTag && b >= kPlayerTagBase) player = b - kPlayerTagBase;
    if (b == kBallTag && a >= kPlayerTagBase) player = a - kPlayerTagBase;
    if (!player) return;
    last_ = *player;
    // The ball passing through its kicker touches nobody (rcssserver).
    if (passes_ != player &&
        std::find(touched_.begin(), touched_.end(), *player) == touched_.end()) {
      touched_.push_back(*player);
    }
  }
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    if (contact->GetFixtureA()->GetUserData().pointer == kNetTag ||
        contact->GetFixtureB()->GetUserData().pointer == kNetTag) {
      contact->SetRestitution(0.0f);
    }
    if (passes_) {
      const auto a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
      const auto b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
      const std::uintptr_t kicker = kPlayerTagBase + *passes_;
      if ((a == kBallTag && b == kicker) || (b == kBallTag && a == kicker))
        contact->SetEnabled(false);
    }
  }

 private:
  std::optional<std::size_t>& last_;
  const std::optional<std::size_t>& passes_;
  std::vector<std::size_t>& touched_;
};

World::World(const protocol::ServerParams& params, std::uint64_t seed)
    : params_(params),
      rng_(seed),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      listener_(std::make_unique<ContactListener>(last_toucher_, ball_passes_, touched_)) {
  world_->SetAllowSleeping(false);
  world_->SetContactListener(listener_.get());

  // Static geometry: posts and the wall around field + margin.
  b2BodyDef ground_def;
  b2Body* ground = world_->CreateBody(&ground_def);
  const float hl = static_cast<float>(params_.half_length());
  const float hw = static_cast<float>(params_.half_width());
  const float m = static_cast<float>(params_.pitch_margin);
  // Two-sided edges (Box2D 2.4 chains collide on one side only).
  auto add_edge = [&](b2Vec2 from, b2Vec2 to, std::uintptr_t tag = 0) {
    b2EdgeShape edge;
    edge.SetTwoSided(from, to);
    b2FixtureDef fix;
    fix.shape = &edge;
    fix.friction = 0.0f;
    fix.restitution = 0.0f;
    fix.userData.pointer = tag;
    ground->CreateFixture(&fix);
  };
  const b2Vec2 corners[4] = {
      {-hl - m, -hw - m}, {hl + m, -hw - m}, {hl + m, hw + m}, {-hl - m, hw + m}};
  for (int k = 0; k < 4; ++k) add_edge(corners[k], corners[(k + 1) % 4]);
  const float post_y = static_cast<float>(params_.goal_width / 2.0 + params_.goal_post_radius);
  // Goal nets: the side nets from the posts back to goal_depth, and the back.
  const float depth = static_cast<float>(params_.goal_depth);
  for (const float sx : {-1.0f, 1.0f}) {
    const b2Vec2 net[4] = {{sx * hl, -post_y},
                           {sx * (hl + depth), -post_y},
                           {sx * (hl + depth), post_y},
                           {sx * hl, post_y}};
    for (int k = 0; k < 3; ++k) add_edge(net[k], net[k + 1], kNetTag);
  }
  for (const float x : {-hl, hl}) {
    for (const float y : {-post_y, post_y}) {
      b2CircleShape post;
      post.m_p.Set(x, y);
      post.m_radius = static_cast<float>(params_.goal_post_radius);
      b2FixtureDef fix;
      fix.shape = &post;
      fix.restitution = 0.1f;
      fix.friction = 0.0f;
      ground->CreateFixture(&fix);
    }
  }

  b2BodyDef ball_def;
  ball_def.type = b2_dynamicBody;
  ball_def.bullet = true;
  ball_def.fixedRotation = true;
  ball_def.linearDamping = 0.0f;
  ball_def.userData.pointer = kBallTag;
  ball_body_ = world_->CreateBody(&ball_def);
  add_disc(ball_body_, params_.ball_size, params_.ball_weight, 0.1f);
}

World::~World() = default;

std::size_t World::add_player(const PlayerState& init) {
  const std::size_t index = players_.size();
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.fixedRotation = true;
  def.linearDamping = 0.0f;
  def.position = to_b2(init.pos);
  def.linearVelocity = to_b2(init.vel);
  def.userData.pointer = kPlayerTagBase + index;
  def.enabled = init.enabled;
  b2Body* body = world_->CreateBody(&def);
  add_disc(body, params_.player_size, params_.player_weight, 0.0f);
  player_bodies_.push_back(body);
  players_.push_back(init);
  return index;
}

void World::place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel) {
  ball_.pos = pos;
  ball_.vel = vel;
  ball_.accel.setZero();
  ball_body_->SetTransform(to_b2(pos), 0.0f);
  ball_body_->SetLinearVelocity(to_b2(vel));
}

void World::place_player(std::size_t i, const Eigen::Vector2d& pos,
                         std::optional<Eigen::Vector2d> vel) {
  PlayerState& p = players_.at(i);
  p.pos = pos;
  if (vel) p.vel = *vel;
  player_bodies_[i]->SetTransform(to_b2(pos), 0.0f);
  player_bodies_[i]->SetLinearVelocity(to_b2(p.vel));
}

void World::set_enabled(std::size_t i, bool enabled) {
  players_.at(i).enabled = enabled;
  player_bodies_[i]->SetEnabled(enabled);
}

void World::push_ball(std::size_t kicker, const Eigen::Vector2d& accel) {
  ball_.accel += accel;
  last_toucher_ = kicker;
  kicker_ = kicker;
}

void World::push_player(std::size_t i, const Eigen::Vector2d& accel) {
  players_.at(i).accel += accel;
}

void World::clamp_and_integrate(Eigen::Vector2d& vel, Eigen::Vector2d& accel, double accel_max,
                                double speed_max, double rand) {
  if (accel.x() != 0.0 || accel.y() != 0.0) {
    const double a = accel.norm();
    if (a > accel_max) accel *= accel_max / a;
    vel += accel;
    const double s = vel.norm();
    if (s > speed_max) vel *= speed_max / s;
  }
  if (params_.noise && rand > 0.0) {
    const double r = rand * vel.norm();
    if (r > 0.0) {
      const double nx = rng_.uniform(-r, r);
      const double ny = rng_.uniform(-r, r);
      vel += Eigen::Vector2d(nx, ny);
    }
  }
  accel.setZero();
}

void World::step() {
  // The float state of Box2D is resynchronised from our doubles every cycle,
  // so rounding never accumulates beyond one cycle's motion.
  clamp_and_integrate(ball_.vel, ball_.accel, params_.ball_accel_max, params_.ball_speed_max,
                      params_.ball_rand);
  ball_body_->SetTransform(to_b2(ball_.pos), 0.0f);
  ball_body_->SetLinearVelocity(to_b2(ball_.vel));
  for (std::size_t i = 0; i < players_.size(); ++i) {
    PlayerState& p = players_[i];
    if (!p.enabled) continue;
    clamp_and_integrate(p.vel, p.accel, params_.player_accel_max, params_.player_speed_max,
                        params_.player_rand);
    player_bodies_[i]->SetTransform(to_b2(p.pos), 0.0f);
    player_bodies_[i]->SetLinearVelocity(to_b2(p.vel));
  }

  // rcssserver resolves a collision only where a cycle's move ends in an
  // overlap, so a ball kicked across its kicker's body passes it; Box2D's
  // continuous collision would bounce it back off the kicker.
  ball_passes_.reset();
  if (kicker_ && players_.at(*kicker_).enabled) {
    const PlayerState& k = players_[*kicker_];
    const double end_gap = ((ball_.pos + ball_.vel) - (k.pos + k.vel)).norm();
    if (end_gap > params_.player_size + params_.ball_size) ball_passes_ = kicker_;
  }
  kicker_.reset();

  touched_.clear();
  const int steps = params_.physics_steps_per_cycle < 2 ? 2 : params_.physics_steps_per_cycle;
  const float dt = 1.0f / static_cast<float>(steps);
  const b2Vec2 ball_start = ball_body_->GetPosition();
  for (int k = 0; k < steps; ++k) world_->Step(dt, 8, 3);

  // Read back. Where Box2D moved an object exactly by its velocity (no
  // contact), keep the double-precision sum; otherwise take Box2D's result.
  auto read_back = [](b2Body* body, const b2Vec2& start, Eigen::Vector2d& pos,
                      Eigen::Vector2d& vel) {
    const b2Vec2 end = body->GetPosition();
    const b2Vec2 v = body->GetLinearVelocity();
    const Eigen::Vector2d moved(static_cast<double>(end.x) - start.x,
                                static_cast<double>(end.y) - start.y);
    const bool free = std::fabs(v.x - static_cast<float>(vel.x())) < 1e-6f &&
                      std::fabs(v.y - static_cast<float>(vel.y())) < 1e-6f &&
                      (moved - vel).norm() < 1e-4;
    if (free) {
      pos += vel;
    } else {
      pos = Eigen::Vector2d(end.x, end.y);
      vel = Eigen::Vector2d(v.x, v.y);
    }
  };
  read_back(ball_body_, ball_start, ball_.pos, ball_.vel);
  ball_.vel *= params_.ball_decay;
  for (std::size_t i = 0; i < players_.size(); ++i) {
    PlayerState& p = players_[i];
    if (!p.enabled) continue;
    read_back(player_bodies_[i], to_b2(p.pos), p.pos, p.vel);
    p.vel *= params_.player_decay;
  }
}

}  // namespace icp::sim
