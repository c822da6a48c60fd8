// moveToStratPos and the body's own formation play against the integrator
// of the server's motion model (field_sim.hpp).
#include <gtest/gtest.h>

#include <memory>

#include "ability_params.hpp"
#include "field_sim.hpp"
#include "icp/agent/abilities/strategic.hpp"
#include "icp/agent/ability_factory.hpp"
#include "icp/agent/formation_play.hpp"

using namespace icp::agent;
using namespace icp::agent::testing;
namespace protocol = icp::protocol;

namespace {

std::shared_ptr<const Formation> f442() {
  static const auto f =
      std::make_shared<const Formation>(Formation::load(std::string(ICP_FORMATION_DIR) + "/442.json"));
  return f;
}

/// Player `unum` of the left team is the controlled one.
struct Pitch {
  FieldSim f;
  WorldModel wm;
  Pitch(int unum, Vec2 me, Vec2 ball, const char* mode = "play_on", double body = 0) {
    f.add_player('l', unum, me, body);
    f.fs.ball_pos = ball;
    f.fs.play_mode = mode;
    wm.set_identity('l', unum);
    wm.update(f.fs);
  }
  void step(const BodyCommand& c) {
    f.step(c);
    wm.update(f.fs);
  }
};

}  // namespace

TEST(MoveToStratPos, BeforeKickOffMovesToTheKickOffPositionAndStays) {
  Pitch p(7, {-52, 30}, {0, 0}, "before_kick_off");
  MoveToStratPos a(f442());
  AbilityStep s = a.step(p.wm);
  ASSERT_EQ(s.status, AbilityStep::kRunning);
  const auto* move = std::get_if<protocol::MoveCmd>(&s.command);
  ASSERT_NE(move, nullptr);
  EXPECT_TRUE(Vec2(move->x, move->y).isApprox(f442()->kick_off_position(7)));
  p.step(s.command);
  s = a.step(p.wm);
  EXPECT_EQ(s.status, AbilityStep::kRunning);
  EXPECT_FALSE(std::holds_alternative<protocol::MoveCmd>(s.command));  // there: no second move
}

TEST(MoveToStratPos, InPlayRunsToTheHomePositionOfTheBallAndKeepsRunning) {
  const Vec2 ball(20, 10);
  Pitch p(7, {-30, -20}, ball);
  const Vec2 home = f442()->home(7, ball);
  ASSERT_GT((home - Vec2(-30, -20)).norm(), 20.0);
  MoveToStratPos a(f442());
  int arrived = -1;
  for (int c = 0; c < 80 && arrived < 0; ++c) {
    const AbilityStep s = a.step(p.wm);
    ASSERT_EQ(s.status, AbilityStep::kRunning);
    EXPECT_FALSE(std::holds_alternative<protocol::MoveCmd>(s.command)) << "no move in play_on";
    p.step(s.command);
    if ((p.wm.self()->pos - home).norm() <= MoveToStratPos::kTolerance) arrived = c;
  }
  ASSERT_GE(arrived, 0) << "not within 1 m of " << home.transpose() << " in 80 cycles";
  // Persistent: there it stays (no dash) and goes on running.
  for (int c = 0; c < 10; ++c) {
    const AbilityStep s = a.step(p.wm);
    EXPECT_EQ(s.status, AbilityStep::kRunning);
    EXPECT_FALSE(std::holds_alternative<protocol::DashCmd>(s.command));
    p.step(s.command);
  }
  EXPECT_LE((p.wm.self()->pos - home).norm(), MoveToStratPos::kTolerance);
  // The ball goes to the other wing and deep: so does the target.
  p.f.fs.ball_pos = {-40, -25};
  p.wm.update(p.f.fs);
  EXPECT_GT((MoveToStratPos::target(*f442(), p.wm) - home).norm(), 15.0);
  const BodyCommand next = a.step(p.wm).command;
  EXPECT_FALSE(std::holds_alternative<std::monostate>(next)) << "off again: it turns or dashes";
}

TEST(MoveToStratPos, KickOffAndHalfTimeUseTheKickOffPositions) {
  for (const char* mode : {"kick_off_l", "kick_off_r", "first_half_over", "goal_l_1"}) {
    Pitch p(4, {0, 0}, {30, 0}, mode);
    EXPECT_TRUE(MoveToStratPos::target(*f442(), p.wm).isApprox(f442()->kick_off_position(4)))
        << mode;
  }
  Pitch p(4, {0, 0}, {30, 0}, "free_kick_r");
  EXPECT_TRUE(MoveToStratPos::target(*f442(), p.wm).isApprox(f442()->home(4, {30, 0})));
}

TEST(MoveToStratPos, FromTheTableWithTheBodysFormationOrFailingWithoutOne) {
  std::string reason;
  auto a = make_ability(command("moveToStratPos", {}), reason, AbilityContext{f442()});
  ASSERT_NE(a, nullptr) << reason;
  EXPECT_STREQ(a->name(), "moveToStratPos");
  Pitch p(7, {-30, -20}, {0, 0});
  EXPECT_EQ(a->step(p.wm).status, AbilityStep::kRunning);
  auto none = make_ability(command("moveToStratPos", {}), reason);
  ASSERT_NE(none, nullptr);
  const AbilityStep s = none->step(p.wm);
  EXPECT_EQ(s.status, AbilityStep::kFailed);
  EXPECT_EQ(s.reason, "no_formation");
}

TEST(FormationPlay, WithTheBallNearTheGoalItShoots) {
  Pitch p(9, {38, 0}, {38.6, 0});
  FormationPlay play(f442());
  BodyCommand c = play.step(p.wm);
  EXPECT_EQ(play.last_choice(), FormationPlay::Choice::kKick);
  for (int i = 0; i < 3 && p.wm.self()->kickable; ++i) {
    p.step(c);
    c = play.step(p.wm);
  }
  EXPECT_GT(p.wm.ball().vel.x(), 1.5) << "towards the goal";
  EXPECT_LT(std::fabs(p.wm.ball().vel.y()), 0.5 * p.wm.ball().vel.x());
}

TEST(FormationPlay, PassesToAnOpenTeammateAheadElseClears) {
  Pitch p(6, {-20, 0}, {-19.5, 0});
  p.f.add_player('l', 9, {-5, 6});
  p.f.add_player('r', 4, {10, -20});
  p.wm.update(p.f.fs);
  EXPECT_STREQ(FormationPlay::choose_kick(p.wm)->name(), "directPass");
  p.f.fs.players.back().pos = {-6, 7};  // an opponent beside the teammate
  p.wm.update(p.f.fs);
  EXPECT_STREQ(FormationPlay::choose_kick(p.wm)->name(), "kickTo");
}

TEST(FormationPlay, OnlyTheTeammateFirstAtTheBallGoesForIt) {
  // Player 7 at (-10, 0), player 8 at (10, 0), the ball at (5, 0): 8 goes.
  Pitch seven(7, {-10, 0}, {5, 0});
  seven.f.add_player('l', 8, {10, 0});
  seven.wm.update(seven.f.fs);
  Pitch eight(8, {10, 0}, {5, 0}, "play_on", 180);
  eight.f.add_player('l', 7, {-10, 0});
  eight.wm.update(eight.f.fs);
  EXPECT_EQ(FormationPlay::chaser(seven.wm), 8);
  EXPECT_EQ(FormationPlay::chaser(eight.wm), 8);
  FormationPlay p7(f442()), p8(f442());
  (void)p7.step(seven.wm);
  EXPECT_EQ(p7.last_choice(), FormationPlay::Choice::kPosition);
  // 8 runs to the ball and gets it kickable.
  bool kickable = false;
  for (int c = 0; c < 20 && !kickable; ++c) {
    const BodyCommand cmd = p8.step(eight.wm);
    EXPECT_EQ(p8.last_choice(), FormationPlay::Choice::kIntercept);
    eight.step(cmd);
    kickable = eight.wm.self()->kickable;
  }
  EXPECT_TRUE(kickable);
  // In the opponents' free kick nobody goes.
  eight.f.fs.players[0].pos = {10, 0};
  eight.f.fs.play_mode = "free_kick_r";
  eight.wm.update(eight.f.fs);
  (void)p8.step(eight.wm);
  EXPECT_EQ(p8.last_choice(), FormationPlay::Choice::kPosition);
}

TEST(FormationPlay, TheGoalieCatchesInItsPenaltyAreaButNotABackPass) {
  Pitch p(1, {-50, 0}, {-49.4, 0.4}, "play_on", 90);
  p.f.fs.players[0].goalie = true;
  p.f.add_player('l', 2, {-40, 10});
  p.wm.update(p.f.fs);
  ASSERT_TRUE(p.wm.self()->goalie);
  FormationPlay play(f442());
  const BodyCommand c = play.step(p.wm);
  EXPECT_EQ(play.last_choice(), FormationPlay::Choice::kCatch);
  const auto* caught = std::get_if<protocol::CatchCmd>(&c);
  ASSERT_NE(caught, nullptr);
  // The ball is at 33.7 degrees, the body at 90: the catch turns -56.3.
  EXPECT_NEAR(caught->dir, direction_of(Vec2(0.6, 0.4)) - 90, 1e-9);
  // Not again within catch_ban_cycle (5) cycles of a catch.
  EXPECT_FALSE(FormationPlay::should_catch(p.wm, p.wm.cycle() - 4));
  EXPECT_TRUE(FormationPlay::should_catch(p.wm, p.wm.cycle() - 5));
  // A teammate's kick last: a catch would be a back pass.
  p.f.step(BodyCommand{});
  p.f.fs.ball_pos = {-49.4, 0.4};
  p.f.fs.players[1].kicked = true;
  p.wm.update(p.f.fs);
  ASSERT_EQ(p.wm.last_kicker(), 2);
  EXPECT_FALSE(FormationPlay::should_catch(p.wm, -1000));
  // Outside the penalty area, or not the goalie: no catch.
  Pitch out(1, {-30, 0}, {-29.4, 0});
  out.f.fs.players[0].goalie = true;
  out.wm.update(out.f.fs);
  EXPECT_FALSE(FormationPlay::should_catch(out.wm, -1000));
  Pitch field(5, {-50, 0}, {-49.4, 0});
  EXPECT_FALSE(FormationPlay::should_catch(field.wm, -1000));
}

TEST(FormationPlay, TheGoalieGoesForTheBallOnlyInItsPenaltyArea) {
  Pitch far(7, {-5, 0}, {-19, 0});
  far.f.add_player('l', 1, {-20, 0}).goalie = true;
  far.wm.update(far.f.fs);
  EXPECT_EQ(FormationPlay::chaser(far.wm), 7) << "the goalie keeps its goal";
  Pitch near(7, {-30, 0}, {-45, 0});
  near.f.add_player('l', 1, {-50, 0}).goalie = true;
  near.wm.update(near.f.fs);
  EXPECT_EQ(FormationPlay::chaser(near.wm), 1);
}
