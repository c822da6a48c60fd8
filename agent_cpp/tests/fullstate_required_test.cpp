// The basic agent's world model is built from (fullstate ...) only: on a
// server that sends its side none (rcssserver's default, fullstate_l 0) it
// stops before the game with an error naming server::fullstate_l, instead of
// playing on with a world model that never updates (issue 16 item 9).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "fake_server.hpp"
#include "icp/agent/basic_agent.hpp"

using namespace icp::agent;
using icp::agent::testing::FakeServer;
using namespace std::chrono_literals;

namespace {

/// What the body's run ended with after the server's `server_param`.
std::optional<std::string> run_after(const std::string& server_param, bool& said_bye) {
  FakeServer server;
  AgentConfig cfg;
  cfg.team = "fullstate";
  cfg.unum = 2;
  cfg.port = server.port();
  cfg.sync = true;
  cfg.wait_controller_ms = 200;
  cfg.blackboard = "/icp_bb_test_fullstate_" + std::to_string(getpid());
  Logger log{Logger::kError, "fullstate_test"};
  auto agent = std::make_unique<BasicAgent>(cfg, log);
  std::atomic<bool> stop{false};
  std::optional<std::string> error;
  std::atomic<bool> ended{false};
  std::thread body([&] {
    try {
      agent->connect();
      agent->run(stop);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    ended = true;
  });
  server.accept();
  server.send(server_param);
  said_bye = false;
  for (auto text = server.receive(1000ms); text; text = server.receive(300ms)) {
    if (*text == "(bye)") said_bye = true;
  }
  for (int i = 0; i < 100 && !ended; ++i) std::this_thread::sleep_for(10ms);
  stop = true;
  body.join();
  return error;
}

TEST(FullstateRequired, WithoutFullStateForItsSideTheBodyStopsNamingTheParameter) {
  bool bye = false;
  const auto error = run_after("(server_param (fullstate_l 0) (fullstate_r 1) (synch_mode 1))", bye);
  ASSERT_TRUE(error.has_value()) << "the body played on without a full state";
  EXPECT_NE(error->find("server::fullstate_l"), std::string::npos) << *error;
  EXPECT_TRUE(bye);
}

TEST(FullstateRequired, WithFullStateTheBodyPlaysOn) {
  bool bye = false;
  const auto error = run_after("(server_param (fullstate_l 1) (fullstate_r 0) (synch_mode 1))", bye);
  EXPECT_FALSE(error.has_value()) << *error;
  EXPECT_FALSE(bye);
}

}  // namespace
