// The abilities in the project's soccer server (synchronous mode, noise
// off): a real BasicAgent in a thread, driven through its blackboard by a
// ControllerBlackboard as the Prolog side would.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "ability_params.hpp"
#include "icp/agent/abilities/coarse.hpp"
#include "icp/agent/basic_agent.hpp"
#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/agent/motion.hpp"
#include "server_process.hpp"

using namespace icp::agent;
using namespace icp::agent::testing;
using icp::agent::testing::ServerProcess;

namespace {

std::string scenario(const char* name) { return std::string(ICP_AGENT_SCENARIO_DIR) + "/" + name; }

/// One basic agent connected to the server, running in a thread, with the
/// controller side of its blackboard.
class Player {
 public:
  Player(int port, int unum, bool sync = true, double ball_filter = 1.0)
      : log_(Logger::kWarn, "agent") {
    AgentConfig cfg;
    cfg.ball_filter = ball_filter;
    cfg.team = "icptest";
    cfg.unum = unum;
    cfg.port = port;
    cfg.sync = sync;
    cfg.server_timeout_s = 5;
    cfg.blackboard = "/icp_bb_srvtest_" + std::to_string(getpid()) + "_" + std::to_string(unum);
    agent_ = std::make_unique<BasicAgent>(cfg, log_);
    agent_->set_cycle_hook([this](const WorldModel& wm) {
      std::lock_guard<std::mutex> lock(m_);
      worlds_[wm.cycle()] = wm;
    });
    ctl_ = std::make_unique<bb::ControllerBlackboard>(agent_->blackboard_name());
  }
  ~Player() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  /// Queues an ability (picked up at the first cycle after connecting).
  std::uint64_t send(const char* ability, std::initializer_list<bb::Param> params) {
    bb::Command c;
    c.id = ++next_id_;
    std::snprintf(c.ability, sizeof c.ability, "%s", ability);
    for (const auto& p : params) c.params[c.num_params++] = p;
    EXPECT_TRUE(ctl_->send(c));
    return c.id;
  }
  void connect() { agent_->connect(); }
  void start() {
    thread_ = std::thread([this] { agent_->run(stop_); });
  }

  /// Waits for the end of ability `id`; returns the event, or nullopt after `seconds`.
  std::optional<bb::Event> wait_end(std::uint64_t id, std::optional<bb::Event>* started = nullptr,
                                    double seconds = 30) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::size_t next = 0;  // events already taken are looked at first
    while (std::chrono::steady_clock::now() < deadline) {
      while (auto e = ctl_->pop_event()) seen_.push_back(*e);
      for (; next < seen_.size(); ++next) {
        const bb::Event& e = seen_[next];
        if (e.id != id) continue;
        if (e.kind == bb::Event::kStarted && started) *started = e;
        if (e.kind == bb::Event::kDone || e.kind == bb::Event::kFailed) return e;
      }
      ctl_->wait_event(20'000'000);
    }
    return std::nullopt;
  }
  /// Waits until an event satisfies `pred` (true) or `seconds` passed (false).
  template <class Pred>
  bool wait_for(Pred pred, double seconds = 30) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::size_t next = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      while (auto e = ctl_->pop_event()) seen_.push_back(*e);
      for (; next < seen_.size(); ++next)
        if (pred(seen_[next])) return true;
      ctl_->wait_event(20'000'000);
    }
    return false;
  }
  /// Waits until `cycle` has been seen (or `seconds` passed).
  void wait_cycle(int cycle, double seconds = 30) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline && latest_cycle() < cycle) {
      ctl_->wait_event(20'000'000);
      while (auto e = ctl_->pop_event()) seen_.push_back(*e);
    }
  }
  int latest_cycle() {
    std::lock_guard<std::mutex> lock(m_);
    return worlds_.empty() ? -1 : worlds_.rbegin()->first;
  }
  std::optional<WorldModel> world_at(int cycle) {
    std::lock_guard<std::mutex> lock(m_);
    auto it = worlds_.find(cycle);
    if (it == worlds_.end()) return std::nullopt;
    return it->second;
  }
  std::map<int, WorldModel> worlds() {
    std::lock_guard<std::mutex> lock(m_);
    return worlds_;
  }
  const std::vector<bb::Event>& seen() const { return seen_; }

 private:
  Logger log_;
  std::unique_ptr<BasicAgent> agent_;
  std::unique_ptr<bb::ControllerBlackboard> ctl_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex m_;
  std::map<int, WorldModel> worlds_;
  std::vector<bb::Event> seen_;
  std::uint64_t next_id_ = 0;
};

std::string reason_of(const std::optional<bb::Event>& e) {
  return e ? std::string(e->reason) : "timeout";
}

}  // namespace

TEST(InServer, InterceptReachesTheRollingBallWithinOneCycleOfItsPrediction) {
  ServerProcess server(ICP_SERVER_EXE, scenario("intercept.json"));
  Player p(server.player_port(), 7);
  const auto id = p.send("intercept", {});
  p.connect();
  p.start();
  std::optional<bb::Event> started;
  const auto end = p.wait_end(id, &started);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  ASSERT_TRUE(started.has_value());
  const auto w0 = p.world_at(static_cast<int>(started->cycle));
  ASSERT_TRUE(w0.has_value());
  const auto plan = predict_interception(*w0, *w0->self(), w0->params().kickable_distance() - 0.03,
                                         Intercept::kHorizon);
  ASSERT_TRUE(plan.has_value());
  const int predicted = static_cast<int>(started->cycle) + plan->cycles;
  std::printf("intercept: started %lld, predicted %d, done %lld\n",
              static_cast<long long>(started->cycle), predicted,
              static_cast<long long>(end->cycle));
  EXPECT_GT(plan->cycles, 5);
  EXPECT_LE(std::abs(static_cast<int>(end->cycle) - predicted), 1)
      << "done at " << end->cycle << ", predicted " << predicted;
  const auto w1 = p.world_at(static_cast<int>(end->cycle));
  ASSERT_TRUE(w1.has_value());
  EXPECT_TRUE(w1->self()->kickable);
}

TEST(InServer, DirectPassReachesAStandingTeammate) {
  ServerProcess server(ICP_SERVER_EXE, scenario("direct_pass.json"));
  Player p(server.player_port(), 2);
  const auto id = p.send("directPass", {num(3), atom("normal")});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  p.wait_cycle(static_cast<int>(end->cycle) + 40);
  bool reached = false;
  for (const auto& [cycle, w] : p.worlds()) {
    if (cycle < end->cycle) continue;
    const PlayerState* r = w.find(3);
    if (r != nullptr && r->kickable && !reached) {
      std::printf("directPass: done %lld, at the receiver in cycle %d\n",
                  static_cast<long long>(end->cycle), cycle);
      reached = true;
    }
  }
  EXPECT_TRUE(reached);
  bool pass_event = false;
  for (const auto& e : p.seen()) pass_event |= e.kind == bb::Event::kPassReceived && e.player == 3;
  EXPECT_TRUE(pass_event);
}

TEST(InServer, KickToStopsWithinOneMetreOfItsTarget) {
  ServerProcess server(ICP_SERVER_EXE, scenario("kick_to.json"));
  Player p(server.player_port(), 7);
  const auto id = p.send("kickTo", {pt(14.0, -6.0), num(0.0)});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  p.wait_cycle(static_cast<int>(end->cycle) + 80);
  const auto w = p.world_at(p.latest_cycle());
  ASSERT_TRUE(w.has_value());
  std::printf("kickTo: done %lld, ball rests %.3f m from the target\n",
              static_cast<long long>(end->cycle), (w->ball().pos - Vec2(14.0, -6.0)).norm());
  EXPECT_LT(w->ball().vel.norm(), 0.05);
  EXPECT_LT((w->ball().pos - Vec2(14.0, -6.0)).norm(), 1.0) << w->ball().pos.transpose();
}

TEST(InServer, MoveToPosArrivesWithinTolerance) {
  ServerProcess server(ICP_SERVER_EXE, scenario("move_to_pos.json"));
  Player p(server.player_port(), 7);
  const auto id = p.send("moveToPos", {pt(5.0, 3.0), num(0.5)});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  const auto w = p.world_at(static_cast<int>(end->cycle));
  ASSERT_TRUE(w.has_value());
  std::printf("moveToPos: done %lld at %.3f m\n", static_cast<long long>(end->cycle),
              (w->self()->pos - Vec2(5.0, 3.0)).norm());
  EXPECT_LE((w->self()->pos - Vec2(5.0, 3.0)).norm(), 0.5);
  EXPECT_GT(end->cycle, 10);
}

TEST(InServer, GoalShotScoresAgainstAnEmptyGoalFrom20m) {
  ServerProcess server(ICP_SERVER_EXE, scenario("goal_shot.json"));
  Player p(server.player_port(), 9);
  const auto id = p.send("goalShot", {});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  p.wait_cycle(static_cast<int>(end->cycle) + 30);
  bool goal = false;
  for (const auto& e : p.seen())
    goal |= e.kind == bb::Event::kPlaymode && std::strcmp(e.text, "goal_own") == 0;
  EXPECT_TRUE(goal);
  const auto w = p.world_at(p.latest_cycle());
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->score_own(), 1);
}

TEST(InServer, BadCommandsFailAndANewCommandPreempts) {
  ServerProcess server(ICP_SERVER_EXE, scenario("move_to_pos.json"));
  Player p(server.player_port(), 7);
  const auto bad = p.send("fly", {});
  const auto bad_params = p.send("kickTo", {atom("here")});
  const auto run = p.send("moveToPos", {pt(45.0, 30.0), num(0.5)});
  p.connect();
  p.start();
  const auto e1 = p.wait_end(bad);
  ASSERT_TRUE(e1.has_value());
  EXPECT_EQ(e1->kind, bb::Event::kFailed);
  EXPECT_STREQ(e1->reason, "unknown_ability");
  const auto e2 = p.wait_end(bad_params);
  ASSERT_TRUE(e2.has_value());
  EXPECT_STREQ(e2->reason, "bad_params");
  p.wait_cycle(5);
  const auto stop = p.send("stop", {});
  const auto e3 = p.wait_end(run);
  ASSERT_TRUE(e3.has_value());
  EXPECT_EQ(e3->kind, bb::Event::kFailed);
  EXPECT_STREQ(e3->reason, "preempted");
  const auto e4 = p.wait_end(stop);
  ASSERT_TRUE(e4.has_value());
  EXPECT_EQ(e4->kind, bb::Event::kDone);
  EXPECT_EQ(e4->cycle, e3->cycle);
}

TEST(InServer, DirectPassThenReceivePassBetweenTwoAgents) {
  ServerProcess server(ICP_SERVER_EXE, scenario("pass_and_receive.json"));
  Player sender(server.player_port(), 2);
  Player receiver(server.player_port(), 3);
  const auto pass = sender.send("directPass", {num(3), atom("pass_NORMAL")});
  const auto receive = receiver.send("receivePass", {});
  sender.connect();
  receiver.connect();
  sender.start();
  receiver.start();
  const auto e1 = sender.wait_end(pass);
  ASSERT_TRUE(e1.has_value());
  EXPECT_EQ(e1->kind, bb::Event::kDone) << reason_of(e1);
  const auto e2 = receiver.wait_end(receive);
  ASSERT_TRUE(e2.has_value());
  ASSERT_EQ(e2->kind, bb::Event::kDone) << reason_of(e2);
  const auto w = receiver.world_at(static_cast<int>(e2->cycle));
  ASSERT_TRUE(w.has_value());
  std::printf("receivePass: done %lld, ball speed %.3f\n", static_cast<long long>(e2->cycle),
              w->ball().vel.norm());
  EXPECT_TRUE(w->self()->kickable);
  EXPECT_LT(w->ball().vel.norm(), 0.15);
  bool pass_event = false;
  for (const auto& e : receiver.seen())
    pass_event |= e.kind == bb::Event::kPassReceived && e.player == 3;
  EXPECT_TRUE(pass_event);
}

TEST(InServer, DribbleTakesTheBallToItsTarget) {
  ServerProcess server(ICP_SERVER_EXE, scenario("dribble.json"));
  Player p(server.player_port(), 7);
  const auto id = p.send("dribble", {pt(15.0, 5.0)});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  const auto w = p.world_at(static_cast<int>(end->cycle));
  ASSERT_TRUE(w.has_value());
  std::printf("dribble: done %lld, ball %.3f m from the target\n",
              static_cast<long long>(end->cycle), (w->ball().pos - Vec2(15.0, 5.0)).norm());
  EXPECT_TRUE(w->self()->kickable);
  EXPECT_LE((w->ball().pos - Vec2(15.0, 5.0)).norm(), 1.5);
}

TEST(InServer, GoalShotAgainstTheBlockingGoalieOfTheSimScenario) {
  ServerProcess server(ICP_SERVER_EXE, std::string(ICP_SIM_SCENARIO_DIR) + "/goal_shot.json");
  Player p(server.player_port(), 9);
  const auto id = p.send("goalShot", {});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  // The scenario ends with the goal.
  EXPECT_TRUE(p.wait_for(
      [](const bb::Event& e) {
        return e.kind == bb::Event::kPlaymode && std::strcmp(e.text, "goal_own") == 0;
      },
      10));
}

TEST(InServer, RightSideSeesAndMovesInItsOwnFrame) {
  ServerProcess server(ICP_SERVER_EXE, scenario("right_side.json"));
  Player p(server.player_port(), 4);
  const auto id = p.send("moveToPos", {pt(-15.0, 0.0), num(0.5)});
  p.connect();
  p.start();
  p.wait_cycle(0);
  const auto w0 = p.world_at(0);
  ASSERT_TRUE(w0.has_value());
  EXPECT_EQ(w0->side(), 'r');
  ASSERT_NE(w0->self(), nullptr);
  EXPECT_NEAR((w0->self()->pos - Vec2(-10.0, -5.0)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(normalize_angle(w0->self()->body), 0.0, 1e-6);
  EXPECT_NEAR((w0->ball().pos - Vec2(-20.0, 3.0)).norm(), 0.0, 1e-6);
  const PlayerState* keeper = w0->find(-1);
  ASSERT_NE(keeper, nullptr);
  EXPECT_NEAR(keeper->pos.x(), 52.0, 1e-6);
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  const auto w = p.world_at(static_cast<int>(end->cycle));
  ASSERT_TRUE(w.has_value());
  EXPECT_LE((w->self()->pos - Vec2(-15.0, 0.0)).norm(), 0.5);
}

TEST(InServer, InterceptInRealTimeMode) {
  ServerProcess server(ICP_SERVER_EXE, scenario("intercept.json"), 1, /*sync=*/false);
  Player p(server.player_port(), 7, /*sync=*/false);
  const auto id = p.send("intercept", {});
  p.connect();
  p.start();
  const auto end = p.wait_end(id);
  ASSERT_TRUE(end.has_value());
  ASSERT_EQ(end->kind, bb::Event::kDone) << reason_of(end);
  const auto w = p.world_at(static_cast<int>(end->cycle));
  ASSERT_TRUE(w.has_value());
  EXPECT_TRUE(w->self()->kickable);
  bool cycles_seen = false;
  for (const auto& e : p.seen()) cycles_seen |= e.kind == bb::Event::kCycle && e.cycle > 0;
  EXPECT_TRUE(cycles_seen);
}

TEST(InServer, InterceptWithServerNoiseAndTheBallFilter) {
  for (int seed : {1, 2, 3}) {
    ServerProcess server(ICP_SERVER_EXE, scenario("intercept.json"), seed, true, /*noise=*/true);
    Player p(server.player_port(), 7, true, /*ball_filter=*/0.7);
    const auto id = p.send("intercept", {});
    p.connect();
    p.start();
    const auto end = p.wait_end(id);
    ASSERT_TRUE(end.has_value());
    EXPECT_EQ(end->kind, bb::Event::kDone) << "seed " << seed << ": " << reason_of(end);
  }
}
