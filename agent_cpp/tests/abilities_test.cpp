// Abilities run on the world model against an integrator of the server's
// motion model (no server): their contracts end as promised.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>

#include "ability_params.hpp"
#include "field_sim.hpp"
#include "icp/agent/abilities/ball_sender.hpp"
#include "icp/agent/abilities/coarse.hpp"
#include "icp/agent/abilities/fine.hpp"
#include "icp/agent/abilities/medium.hpp"
#include "icp/agent/ability_factory.hpp"
#include "icp/agent/ability_table.hpp"
#include "icp/agent/motion.hpp"

using namespace icp::agent;
using namespace icp::agent::testing;
using icp::agent::testing::FieldSim;

namespace {

struct AbilityRun {
  AbilityStep::Status status = AbilityStep::kRunning;
  std::string reason;
  int cycles = 0;        ///< steps until the end
  int end_cycle = 0;     ///< server cycle of the world in which it ended
  WorldModel end_world;  ///< the world in which it ended
};

/// Steps `a` on `f` (player `f.self`, own side l) until it ends or `max` cycles.
AbilityRun run(Ability& a, FieldSim& f, WorldModel& wm, int max = 300) {
  AbilityRun r;
  for (; r.cycles < max; ++r.cycles) {
    wm.update(f.fs);
    const AbilityStep s = a.step(wm);
    if (s.status != AbilityStep::kRunning) {
      r.status = s.status;
      r.reason = s.reason;
      r.end_cycle = f.fs.time;
      r.end_world = wm;
      f.step(s.command);
      wm.update(f.fs);
      return r;
    }
    f.step(s.command);
  }
  return r;
}

void idle(FieldSim& f, int cycles) {
  for (int i = 0; i < cycles; ++i) f.step(BodyCommand{});
}

/// Steps `a` on `f` until it ends (at most `max` steps), then updates `wm`.
void run_to_end(Ability& a, FieldSim& f, WorldModel& wm, int max) {
  for (int i = 0; i < max; ++i) {
    wm.update(f.fs);
    const auto st = a.step(wm);
    if (st.status != AbilityStep::kRunning) break;
    f.step(st.command);
  }
  wm.update(f.fs);
}

struct Scene {
  FieldSim f;
  WorldModel wm;
  explicit Scene(Vec2 me, double body = 0, Vec2 ball = {0, 0}, Vec2 ball_vel = {0, 0}) {
    f.add_player('l', 7, me, body);
    f.fs.ball_pos = ball;
    f.fs.ball_vel = ball_vel;
    wm.set_identity('l', 7);
  }
};

}  // namespace

TEST(Factory, BuildsAndRefuses) {
  std::string reason;
  EXPECT_NE(make_ability(command("intercept", {}), reason), nullptr);
  EXPECT_EQ(reason, "");
  EXPECT_NE(make_ability(command("kickTo", {pt(1, 2), num(0.5)}), reason), nullptr);
  EXPECT_NE(make_ability(command("directPass", {num(9), atom("fast")}), reason), nullptr);
  EXPECT_NE(make_ability(command("moveToPos", {pt(1, 2)}), reason), nullptr);
  EXPECT_EQ(make_ability(command("fly", {}), reason), nullptr);
  EXPECT_EQ(reason, "unknown_ability");
  EXPECT_EQ(make_ability(command("kickTo", {num(1), num(2)}), reason), nullptr);
  EXPECT_EQ(reason, "bad_params");
  EXPECT_EQ(make_ability(command("directPass", {num(9), atom("warp")}), reason), nullptr);
  EXPECT_EQ(make_ability(command("dash", {}), reason), nullptr);
  EXPECT_EQ(reason, "bad_params");
}

// The table is the one declaration: every row builds from parameters of its
// declared types, under its own name, and is published unchanged.
TEST(Factory, EveryTableRowBuildsFromItsDeclaredTypes) {
  const auto decls = ability_decls();
  ASSERT_EQ(decls.size(), ability_table().size());
  std::size_t i = 0;
  for (const AbilityEntry& e : ability_table()) {
    bb::Command c;
    std::snprintf(c.ability, sizeof c.ability, "%.*s", static_cast<int>(e.name.size()),
                  e.name.data());
    for (bb::ParamType t : e.params)
      c.params[c.num_params++] = t == bb::ParamType::kPoint  ? pt(3, 4)
                                 : t == bb::ParamType::kAtom ? atom("fast")
                                                             : num(2);
    std::string reason;
    const auto a = make_ability(c, reason);
    ASSERT_NE(a, nullptr) << e.name << " with " << e.params.size() << " parameters: " << reason;
    EXPECT_EQ(std::string_view(a->name()), e.name);
    EXPECT_EQ(std::string_view(decls[i].name), e.name);
    EXPECT_EQ(decls[i].num_params, e.params.size());
    EXPECT_EQ(std::string_view(decls[i].ends), e.ends);
    EXPECT_FALSE(e.ends.empty()) << e.name;
    ++i;
  }
}

TEST(Factory, WrongTypeOrCountIsBadParams) {
  std::string reason;
  EXPECT_EQ(make_ability(command("moveToPos", {num(1)}), reason), nullptr);
  EXPECT_EQ(reason, "bad_params");
  EXPECT_EQ(make_ability(command("moveToPos", {pt(1, 2), num(1), num(2)}), reason), nullptr);
  EXPECT_EQ(reason, "bad_params");
  EXPECT_EQ(make_ability(command("moveToPos", {pt(1, 2), num(-1)}), reason), nullptr);
  EXPECT_EQ(reason, "bad_params");
  EXPECT_NE(make_ability(command("directPass", {num(9), num(1.2)}), reason), nullptr);
  EXPECT_NE(make_ability(command("holdBall", {num(3), pt(1, 2)}), reason), nullptr);
  EXPECT_EQ(make_ability(command("holdBall", {num(0)}), reason), nullptr);
  EXPECT_EQ(reason, "bad_params");
}

TEST(Fine, OneCommandThenDone) {
  Scene s({0, 0}, 0, {5, 0});
  s.wm.update(s.f.fs);
  Dash dash(80);
  const auto d = dash.step(s.wm);
  EXPECT_EQ(d.status, AbilityStep::kDone);
  EXPECT_EQ(to_protocol(d.command), "(dash 80 0)");
  Kick kick(50, 0);
  const auto k = kick.step(s.wm);
  EXPECT_EQ(k.status, AbilityStep::kFailed);
  EXPECT_EQ(k.reason, "not_kickable");
}

TEST(Fine, ArgumentsAreBoundedToTheServersRanges) {
  // The server refuses a command outside its ranges: the body never sends one.
  Scene s({0, 0}, 0, {0.5, 0});
  s.wm.update(s.f.fs);
  EXPECT_EQ(to_protocol(Dash(150).step(s.wm).command), "(dash 100 0)");
  EXPECT_EQ(to_protocol(Turn(-400).step(s.wm).command), "(turn -180)");
  EXPECT_EQ(to_protocol(Move(1e308, -50).step(s.wm).command), "(move 57.5 -39)");
  EXPECT_EQ(to_protocol(Kick(120, 270).step(s.wm).command), "(kick 100 -90)");
}

TEST(Medium, TurnToPointFacesThePoint) {
  Scene s({0, 0}, 0, {20, 20});
  s.wm.update(s.f.fs);
  TurnToPoint t({0, 10});
  const auto st = t.step(s.wm);
  EXPECT_EQ(st.status, AbilityStep::kDone);
  s.f.step(st.command);
  EXPECT_NEAR(s.f.fs.players[0].body, 90.0, 1e-9);
}

TEST(Medium, KickToPointGivesTheSpeed) {
  Scene s({0, 0}, 0, {0.6, 0});
  s.wm.update(s.f.fs);
  KickToPoint k({10, 10}, 1.2);
  const auto st = k.step(s.wm);
  ASSERT_EQ(st.status, AbilityStep::kDone);
  s.f.step(st.command);
  EXPECT_NEAR(s.f.fs.ball_vel.norm() / s.f.sp.ball_decay, 1.2, 1e-6);
  EXPECT_NEAR(direction_of(s.f.fs.ball_vel), direction_of(Vec2(10, 10) - Vec2(0.6, 0)), 1e-6);
}

TEST(Coarse, InterceptWithinOneCycleOfThePrediction) {
  Scene s({10, 8}, 180, {0, 0}, {1.6, 0.4});
  Intercept a;
  const AbilityRun r = run(a, s.f, s.wm);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  EXPECT_GT(r.cycles, 3);
  EXPECT_LE(std::abs(r.end_cycle - a.predicted_cycle()), 1) << "predicted " << a.predicted_cycle();
  EXPECT_TRUE(r.end_world.self()->kickable);
}

TEST(Coarse, MoveToPosArrivesWithinTolerance) {
  Scene s({0, 0}, 90, {30, 30});
  MoveToPos a({10, -5}, 0.5);
  const AbilityRun r = run(a, s.f, s.wm);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  EXPECT_LE((r.end_world.self()->pos - Vec2(10, -5)).norm(), 0.5);
  EXPECT_LT(r.cycles, 30);
}

TEST(Coarse, KickToStopsNearItsTarget) {
  Scene s({0, 0}, 0, {0.5, 0.2});
  KickTo a({15, 5}, 0.0);
  const AbilityRun r = run(a, s.f, s.wm);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  idle(s.f, 100);
  EXPECT_LT((s.f.fs.ball_pos - Vec2(15, 5)).norm(), 1.0);
}

TEST(Coarse, MultiKickFromBehindThePlayer) {
  Scene s({0, 0}, 0, {-0.6, 0.1});
  KickTo a({20, 0}, 1.2);
  const AbilityRun r = run(a, s.f, s.wm, 10);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  EXPECT_GE(r.cycles, 1);  // one kick cannot do it from behind
  // Follow the ball to its closest approach to the target and check its speed there.
  double best = 1e9, speed = 0;
  for (int i = 0; i < 60; ++i) {
    const double d = (s.f.fs.ball_pos - Vec2(20, 0)).norm();
    if (d < best) {
      best = d;
      speed = s.f.fs.ball_vel.norm() / s.f.sp.ball_decay;
    }
    s.f.step(BodyCommand{});
  }
  EXPECT_LT(best, 2.0);
  EXPECT_NEAR(speed, 1.2, 0.3);
}

TEST(Coarse, DirectPassReachesAStandingTeammate) {
  Scene s({0, 0}, 30, {0.4, -0.3});
  s.f.add_player('l', 9, {18, 9}, 180);
  DirectPass a(9, DirectPass::end_speed_of("normal"));
  const AbilityRun r = run(a, s.f, s.wm, 10);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  bool reached = false;
  for (int i = 0; i < 60 && !reached; ++i) {
    reached = (s.f.fs.ball_pos - s.f.fs.players[1].pos).norm() <= s.f.sp.kickable_distance();
    s.f.step(BodyCommand{});
  }
  EXPECT_TRUE(reached);
}

TEST(Coarse, GoalShotScoresOnAnEmptyGoalFrom20m) {
  Scene s({32.0, 3.0}, 0, {32.5, 3.0});
  GoalShot a;
  const AbilityRun r = run(a, s.f, s.wm, 10);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  bool scored = false;
  for (int i = 0; i < 40 && !scored; ++i) {
    s.f.step(BodyCommand{});
    scored = s.f.fs.ball_pos.x() > 52.5 && std::abs(s.f.fs.ball_pos.y()) < 7.01;
  }
  EXPECT_TRUE(scored);
}

TEST(Coarse, GoalShotAimsAwayFromTheGoalie) {
  Scene s({32.0, 0.0}, 0, {32.5, 0.0});
  s.f.add_player('r', 1, {51.0, -2.0}).goalie = true;
  s.wm.update(s.f.fs);
  EXPECT_GT(GoalShot::best_target(s.wm).y(), 4.0);
  Scene e({32.0, 0.0}, 0, {32.5, 0.0});
  e.wm.update(e.f.fs);
  EXPECT_DOUBLE_EQ(GoalShot::best_target(e.wm).y(), 0.0);
}

TEST(Coarse, ReceivePassStopsTheBall) {
  Scene s({0, 0}, 180, {-15, 2}, {1.3, -0.1});
  ReceivePass a;
  const AbilityRun r = run(a, s.f, s.wm);
  ASSERT_EQ(r.status, AbilityStep::kDone) << r.reason;
  EXPECT_LT(s.wm.ball().vel.norm(), 0.2);
  EXPECT_TRUE(s.wm.self()->kickable || (s.wm.ball().pos - s.wm.self()->pos).norm() < 1.3);
}

TEST(Coarse, DribbleTakesTheBallToTheTarget) {
  Scene s({0, 0}, 0, {0.6, 0});
  Dribble a({15, 4});
  const AbilityRun r = run(a, s.f, s.wm, 200);
  ASSERT_EQ(r.status, AbilityStep::kDone) << r.reason;
  EXPECT_LE((s.wm.ball().pos - Vec2(15, 4)).norm(), 1.5);
}

TEST(Coarse, HoldBallKeepsItKickable) {
  Scene s({0, 0}, 0, {0.7, 0.2}, {0.3, 0});
  s.f.add_player('r', 3, {3, 0});
  HoldBall a(5);
  int kickable_cycles = 0;
  for (int i = 0; i < 6; ++i) {
    s.wm.update(s.f.fs);
    kickable_cycles += s.wm.self()->kickable ? 1 : 0;
    const auto st = a.step(s.wm);
    if (st.status != AbilityStep::kRunning) {
      EXPECT_EQ(st.status, AbilityStep::kDone);
      break;
    }
    s.f.step(st.command);
  }
  EXPECT_EQ(kickable_cycles, 6);
  EXPECT_LT(s.wm.ball().pos.x(), s.wm.self()->pos.x() + 0.2);  // kept away from the opponent at +x
}

// A hold that ends leaves the ball at the player's feet, not rolling away
// from a placing kick: still kickable three cycles after a one-cycle hold
// that began with the ball on the far side.
TEST(Coarse, HoldBallEndsWithTheBallAtRest) {
  Scene s({0, 0}, 0, {-0.6, 0.0});
  s.f.add_player('r', 3, {-4, 0.5});
  HoldBall hold(1);
  run_to_end(hold, s.f, s.wm, 3);
  idle(s.f, 3);
  s.wm.update(s.f.fs);
  EXPECT_TRUE(s.wm.self()->kickable);
  EXPECT_LT(s.wm.ball().vel.norm(), 0.1);
}

// The partner of a double pass holds the ball with the opponent pressing
// 5 m in front (+x) and must then pass it back past the opponent (+x): held
// away from the opponent the ball is behind the partner; held on the side
// of the next kick, the pass back is one kick.
TEST(Coarse, HoldBallTowardTheNextKickNeedsOneKick) {
  const Vec2 next_kick(12, 6);
  for (const bool toward : {false, true}) {
    Scene s({0, 0}, 0, {0.7, 0.0}, {0.3, 0});
    s.f.add_player('r', 3, {5, 0.5});
    HoldBall hold(5, toward ? std::optional<Vec2>(next_kick) : std::nullopt);
    run_to_end(hold, s.f, s.wm, 6);
    ASSERT_TRUE(s.wm.self()->kickable);
    const Vec2 rel = s.wm.ball().pos - s.wm.self()->pos;
    const double off = std::fabs(normalize_angle(direction_of(rel) - direction_of(next_kick)));
    KickTo kick(next_kick, 0.8);
    const AbilityRun r = run(kick, s.f, s.wm, 10);
    ASSERT_EQ(r.status, AbilityStep::kDone);
    if (toward) {
      EXPECT_LT(off, 45.0);
      EXPECT_EQ(r.cycles, 0) << "one kick";
    } else {
      EXPECT_GT(off, 90.0);  // away from the opponent: the wrong side for this kick
    }
  }
}

// With no opponent near, the hold turns the player to face the next kick
// once the ball rests beside it, so that kick has nearly its full power: a
// pass back of 16 m at 0.8 m/cycle (1.76 m/cycle at the foot) is one kick,
// where the ball behind a player facing away allows at most 1.69.
TEST(Coarse, HoldBallTurnsToFaceTheNextKick) {
  const Vec2 next_kick(-16, 0);
  Scene s({0, 0}, 0, {0.7, 0.0}, {0.0, 0});
  s.f.add_player('r', 3, {6, 4});
  HoldBall hold(6, next_kick);
  run_to_end(hold, s.f, s.wm, 7);
  s.wm.update(s.f.fs);
  ASSERT_TRUE(s.wm.self()->kickable);
  EXPECT_LT(std::fabs(normalize_angle(s.wm.self()->body - 180.0)), 10.0);
  KickTo kick(next_kick, 0.8);
  const AbilityRun r = run(kick, s.f, s.wm, 10);
  ASSERT_EQ(r.status, AbilityStep::kDone);
  EXPECT_EQ(r.cycles, 0) << "one kick";
  EXPECT_NEAR(s.f.fs.ball_vel.norm() / s.f.sp.ball_decay, 1.76, 0.05);
}

// An opponent within 3 m on the side of the next kick: the ball is kept 60
// degrees off that side, away from it.
TEST(Coarse, HoldBallTowardTheNextKickAvoidsANearOpponent) {
  Scene s({0, 0}, 0, {0.7, 0.0}, {0.0, 0});
  s.f.add_player('r', 3, {-2.0, 0.3});
  HoldBall hold(4, Vec2(-12, 0));
  run_to_end(hold, s.f, s.wm, 5);
  ASSERT_TRUE(s.wm.self()->kickable);
  const Vec2 rel = s.wm.ball().pos - s.wm.self()->pos;
  const double off = std::fabs(normalize_angle(direction_of(rel) - 180.0));
  EXPECT_GT(off, 40.0);
  EXPECT_LT(off, 90.0);
}

TEST(Coarse, InterceptFailsWhenTheBallIsGone) {
  Scene s({-50, 30}, 0, {40, -30}, {3.0, 0});
  Intercept a;
  const AbilityRun r = run(a, s.f, s.wm, 5);
  EXPECT_EQ(r.status, AbilityStep::kFailed);
  EXPECT_EQ(r.reason, "unreachable");
}
