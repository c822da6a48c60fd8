// The body's synchronous lockstep with its controller (--wait-controller-ms):
// (done) goes to the server only after the controller's report on the
// blackboard, or after the timeout without one; the commands queued up to
// the report start in the next cycle.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ability_params.hpp"
#include "fake_server.hpp"
#include "icp/agent/basic_agent.hpp"
#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/protocol/udp_socket.hpp"

using namespace icp::agent;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace params = icp::agent::testing;
using icp::agent::testing::FakeServer;
using icp::agent::testing::fullstate;

namespace {

/// A basic agent in sync mode on a thread of its own, connected to `server`.
class Body {
 public:
  Body(FakeServer& server, int wait_controller_ms) {
    AgentConfig cfg;
    cfg.team = "lockstep";
    cfg.unum = 2;
    cfg.port = server.port();
    cfg.sync = true;
    cfg.wait_controller_ms = wait_controller_ms;
    cfg.blackboard =
        "/icp_bb_test_lockstep_" + std::to_string(getpid()) + "_" + std::to_string(count_++);
    agent_ = std::make_unique<BasicAgent>(cfg, log_);
  }
  ~Body() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

  const std::string& blackboard() const { return agent_->blackboard_name(); }

  void start(FakeServer& server) {
    thread_ = std::thread([this] {
      agent_->connect();
      agent_->run(stop_);
    });
    server.accept();
  }

 private:
  static inline int count_ = 0;
  Logger log_{Logger::kWarn, "lockstep_test"};
  std::unique_ptr<BasicAgent> agent_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

bool has_prefix(const std::vector<std::string>& texts, const std::string& prefix) {
  for (const auto& t : texts) {
    if (t.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

void take_events(bb::ControllerBlackboard& ctl, std::vector<bb::Event>& out) {
  while (auto e = ctl.pop_event()) out.push_back(*e);
}

}  // namespace

TEST(Lockstep, DoneOnlyAfterTheReportAndItsCommandsInTheNextCycle) {
  FakeServer server;
  Body body(server, 3000);
  bb::ControllerBlackboard ctl(body.blackboard());
  body.start(server);

  server.cycle(0);
  std::vector<std::string> before;
  EXPECT_FALSE(server.await_done(300ms, before)) << "(done) before the controller reported";
  std::vector<bb::Event> events;
  take_events(ctl, events);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().kind, bb::Event::kCycle);
  ASSERT_TRUE(ctl.send(params::command("dash", {params::num(50)})));
  ctl.report_ready();
  const auto reported = Clock::now();
  ASSERT_TRUE(server.await_done(1000ms, before));
  EXPECT_LT(Clock::now() - reported, 500ms);
  EXPECT_FALSE(has_prefix(before, "(dash")) << "a command decided on cycle 0 was sent in it";

  // Cycle 1: the dash decided on cycle 0 goes out; the cycle waits again,
  // now for a report that covers the dash's events too.
  before.clear();
  server.cycle(1);
  EXPECT_FALSE(server.await_done(300ms, before));
  EXPECT_TRUE(has_prefix(before, "(dash 50")) << "the command did not start in the next cycle";
  events.clear();
  take_events(ctl, events);
  bool started = false;
  for (const auto& e : events) started = started || e.kind == bb::Event::kStarted;
  EXPECT_TRUE(started);
  ctl.report_ready();
  EXPECT_TRUE(server.await_done(1000ms, before));
}

TEST(Lockstep, DoneAfterTheTimeoutWithoutAReport) {
  FakeServer server;
  Body body(server, 400);
  bb::ControllerBlackboard ctl(body.blackboard());
  body.start(server);

  const auto sent = Clock::now();
  server.cycle(0);
  std::vector<std::string> before;
  ASSERT_TRUE(server.await_done(3000ms, before));
  const auto waited = Clock::now() - sent;
  EXPECT_GE(waited, 390ms);
  EXPECT_LT(waited, 2000ms);
}

TEST(Lockstep, AReportOfEarlierEventsDoesNotEndTheCycle) {
  FakeServer server;
  Body body(server, 400);
  bb::ControllerBlackboard ctl(body.blackboard());
  body.start(server);

  ctl.report_ready();  // nothing taken yet: the cycle's events are not dealt with
  const auto sent = Clock::now();
  server.cycle(0);
  std::vector<std::string> before;
  ASSERT_TRUE(server.await_done(3000ms, before));
  EXPECT_GE(Clock::now() - sent, 390ms);
}

TEST(Lockstep, AControllerThatGoesAwayDoesNotHoldTheServer) {
  FakeServer server;
  Body body(server, 3000);
  auto ctl = std::make_unique<bb::ControllerBlackboard>(body.blackboard());
  body.start(server);

  server.cycle(0);
  std::vector<std::string> before;
  EXPECT_FALSE(server.await_done(200ms, before));
  const auto gone = Clock::now();
  ctl.reset();  // detaches
  ASSERT_TRUE(server.await_done(3000ms, before));
  EXPECT_LT(Clock::now() - gone, 500ms);

  // Without a controller the body does not wait at all.
  const auto sent = Clock::now();
  server.cycle(1);
  ASSERT_TRUE(server.await_done(3000ms, before));
  EXPECT_LT(Clock::now() - sent, 500ms);
}
