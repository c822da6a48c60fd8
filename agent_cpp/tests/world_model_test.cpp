// The world model: frames, play modes, kickable, kicks and passes, prediction.
#include "icp/agent/world_model.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "field_sim.hpp"

using namespace icp::agent;
using icp::agent::testing::FieldSim;

TEST(Playmode, SidedNamesBecomeOwnAndOpp) {
  EXPECT_EQ(own_playmode("kick_off_l", 'l'), "kick_off_own");
  EXPECT_EQ(own_playmode("kick_off_l", 'r'), "kick_off_opp");
  EXPECT_EQ(own_playmode("free_kick_fault_r", 'r'), "free_kick_fault_own");
  EXPECT_EQ(own_playmode("goal_r_2", 'l'), "goal_opp");
  EXPECT_EQ(own_playmode("goal_l", 'l'), "goal_own");
  EXPECT_EQ(own_playmode("goal_kick_l", 'l'), "goal_kick_own");
  EXPECT_EQ(own_playmode("play_on", 'r'), "play_on");
  EXPECT_EQ(own_playmode("before_kick_off", 'l'), "before_kick_off");
}

TEST(WorldModel, RightSideSeesItsOwnFrame) {
  FieldSim f;
  f.add_player('r', 4, {10, 5}, 0).vel = {0.2, -0.1};
  f.add_player('l', 2, {-1, 0}, 90);
  f.fs.ball_pos = {3, 4};
  f.fs.ball_vel = {1, 0};
  f.fs.play_mode = "kick_off_r";
  WorldModel wm;
  wm.set_identity('r', 4);
  wm.update(f.fs);
  const PlayerState* me = wm.self();
  ASSERT_NE(me, nullptr);
  EXPECT_EQ(me->pos, Vec2(-10, -5));
  EXPECT_EQ(me->vel, Vec2(-0.2, 0.1));
  EXPECT_DOUBLE_EQ(me->body, 180);
  EXPECT_EQ(wm.ball().pos, Vec2(-3, -4));
  EXPECT_EQ(wm.ball().vel, Vec2(-1, 0));
  EXPECT_EQ(wm.playmode(), "kick_off_own");
  const PlayerState* opp = wm.find(-2);
  ASSERT_NE(opp, nullptr);
  EXPECT_DOUBLE_EQ(opp->body, -90);
  EXPECT_FALSE(opp->own_team);
}

TEST(WorldModel, KickableOwnerAndSnapshot) {
  FieldSim f;
  f.add_player('l', 2, {0, 0});
  f.add_player('l', 3, {1.05, 0});
  f.add_player('r', 5, {2.5, 0});
  f.fs.ball_pos = {0.7, 0};
  WorldModel wm;
  wm.set_identity('l', 3);
  wm.update(f.fs);
  EXPECT_TRUE(wm.find(2)->kickable);
  EXPECT_TRUE(wm.find(3)->kickable);
  EXPECT_FALSE(wm.find(-5)->kickable);
  EXPECT_EQ(wm.ball_owner()->unum, 3);
  const auto s = wm.snapshot();
  EXPECT_EQ(s.num_players, 3);
  EXPECT_EQ(s.self_index, 1);
  EXPECT_EQ(s.players[1].ball_owner, 1);
  EXPECT_EQ(s.players[0].ball_owner, 0);
  EXPECT_EQ(s.players[2].own_team, 0);
  EXPECT_EQ(std::string(s.playmode), "play_on");
  EXPECT_EQ(s.side, 1);
}

TEST(WorldModel, PlaymodeChangeIsAnEvent) {
  FieldSim f;
  f.add_player('l', 1, {0, 0});
  WorldModel wm;
  wm.set_identity('l', 1);
  f.fs.play_mode = "before_kick_off";
  auto e0 = wm.update(f.fs);
  ASSERT_EQ(e0.size(), 1u);
  EXPECT_EQ(e0[0].playmode, "before_kick_off");
  f.step(BodyCommand{});
  EXPECT_TRUE(wm.update(f.fs).empty());
  f.fs.play_mode = "kick_off_l";
  f.step(BodyCommand{});
  auto e2 = wm.update(f.fs);
  ASSERT_EQ(e2.size(), 1u);
  EXPECT_EQ(e2[0].kind, WorldEvent::kPlaymode);
  EXPECT_EQ(e2[0].playmode, "kick_off_own");
}

TEST(WorldModel, KickThenPassReceivedByTeammate) {
  FieldSim f;
  f.add_player('l', 7, {0, 0});
  f.add_player('l', 9, {10, 0});
  f.fs.ball_pos = {0.6, 0};
  WorldModel wm;
  wm.set_identity('l', 7);
  wm.update(f.fs);
  f.step(icp::protocol::KickCmd{100, 0});
  auto ev = wm.update(f.fs);
  ASSERT_FALSE(ev.empty());
  EXPECT_EQ(ev.back().kind, WorldEvent::kBallKicked);
  EXPECT_EQ(ev.back().player, 7);
  EXPECT_EQ(wm.last_kicker(), 7);
  bool received = false;
  for (int i = 0; i < 20 && !received; ++i) {
    f.step(BodyCommand{});
    for (const auto& e : wm.update(f.fs))
      if (e.kind == WorldEvent::kPassReceived) {
        EXPECT_EQ(e.player, 9);
        EXPECT_LE((wm.ball().pos - wm.find(9)->pos).norm(), wm.params().kickable_distance());
        received = true;
      }
  }
  EXPECT_TRUE(received);
}

namespace {

/// An opponent (r 4) with the ball at its feet, seen by l 1 far away.
FieldSim opponent_at_the_ball() {
  FieldSim f;
  f.add_player('r', 4, {0, 0});
  f.add_player('l', 1, {-30, 0});
  f.self = 0;
  f.fs.ball_pos = {0.5, 0.3};
  return f;
}

}  // namespace

TEST(WorldModel, KickWithoutFlagIsInferredFromTheVelocity) {
  FieldSim f = opponent_at_the_ball();
  WorldModel wm;
  wm.set_identity('l', 1);
  wm.update(f.fs);
  f.step(icp::protocol::KickCmd{80, 20});
  for (auto& p : f.fs.players) p.kicked = false;  // an older server: no `k` flag
  const auto ev = wm.update(f.fs);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, WorldEvent::kBallKicked);
  EXPECT_EQ(ev[0].player, -4);
  // An undisturbed roll is not a kick.
  f.step(BodyCommand{});
  EXPECT_TRUE(wm.update(f.fs).empty());
}

TEST(WorldModel, TheLastCyclesOfIntStillFollowEachOtherWithoutOverflow) {
  // Found by tests/protocol/test_fuzz_server_message.sh: a full state at time
  // INT_MAX (a clamped huge time) after another made `prev + 1` overflow.
  FieldSim f = opponent_at_the_ball();
  WorldModel wm;
  wm.set_identity('l', 1);
  f.fs.time = std::numeric_limits<int>::max() - 1;
  wm.update(f.fs);
  f.step(icp::protocol::KickCmd{80, 20});
  for (auto& p : f.fs.players) p.kicked = false;
  f.fs.time = std::numeric_limits<int>::max();
  const auto ev = wm.update(f.fs);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, WorldEvent::kBallKicked);
  // The same time again is not a next cycle.
  f.step(icp::protocol::KickCmd{80, -20});
  for (auto& p : f.fs.players) p.kicked = false;
  f.fs.time = std::numeric_limits<int>::max();
  EXPECT_TRUE(wm.update(f.fs).empty());
}

TEST(WorldModel, PredictionMatchesTheMotionModel) {
  FieldSim f;
  f.add_player('l', 1, {0, 0}).vel = {0.5, 0.2};
  f.fs.ball_pos = {5, 5};
  f.fs.ball_vel = {2.0, -1.0};
  WorldModel wm;
  wm.set_identity('l', 1);
  wm.update(f.fs);
  const Vec2 ball10 = wm.ball_pos_in(10);
  const Vec2 me10 = wm.player_pos_in(*wm.self(), 10);
  for (int i = 0; i < 10; ++i) f.step(BodyCommand{});
  EXPECT_NEAR((f.fs.ball_pos - ball10).norm(), 0.0, 1e-9);
  EXPECT_NEAR((f.fs.players[0].pos - me10).norm(), 0.0, 1e-9);
  EXPECT_NEAR((wm.ball_vel_in(10) - f.fs.ball_vel).norm(), 0.0, 1e-9);
}

TEST(WorldModel, BallFilterBlendsObservationAndPrediction) {
  FieldSim f;
  f.add_player('l', 1, {0, 0});
  f.fs.ball_pos = {0, 10};
  f.fs.ball_vel = {1, 0};
  WorldModel wm;
  wm.set_identity('l', 1);
  wm.set_ball_filter(0.5);
  wm.update(f.fs);
  f.step(BodyCommand{});
  f.fs.ball_pos += Vec2(0.2, 0);  // noise
  wm.update(f.fs);
  EXPECT_NEAR(wm.ball().pos.x(), 1.1, 1e-9);
}
