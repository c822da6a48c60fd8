// A body whose blackboard someone else overwrites stops its ability, says
// (bye) and ends with an error within a cycle (issue 17 item 3), instead of
// popping a million garbage commands or spinning on a sequence.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "fake_server.hpp"
#include "icp/agent/basic_agent.hpp"
#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"

using namespace icp::agent;
using icp::agent::testing::FakeServer;
using icp::agent::testing::fullstate;
using namespace std::chrono_literals;

namespace {

/// The segment mapped as another process of the same user would map it.
class RawSegment {
 public:
  explicit RawSegment(const std::string& name) {
    const int fd = shm_open(name.c_str(), O_RDWR, 0);
    EXPECT_GE(fd, 0);
    p_ = mmap(nullptr, sizeof(bb::Segment), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    close(fd);
  }
  ~RawSegment() { munmap(p_, sizeof(bb::Segment)); }
  bb::Segment& operator*() const { return *static_cast<bb::Segment*>(p_); }

 private:
  void* p_ = nullptr;
};

TEST(CorruptBlackboard, TheBodyStopsAndExitsWithAnErrorInsteadOfLooping) {
  FakeServer server;
  AgentConfig cfg;
  cfg.team = "corrupt";
  cfg.unum = 2;
  cfg.port = server.port();
  cfg.sync = true;
  cfg.wait_controller_ms = 500;
  cfg.blackboard = "/icp_bb_test_corrupt_" + std::to_string(getpid());
  Logger log{Logger::kError, "corrupt_test"};
  auto agent = std::make_unique<BasicAgent>(cfg, log);
  std::atomic<bool> stop{false};
  std::optional<bb::ErrorKind> error;
  std::atomic<bool> ended{false};
  std::thread body([&] {
    try {
      agent->connect();
      agent->run(stop);
    } catch (const bb::BlackboardError& e) {
      error = e.kind();
    }
    ended = true;
  });
  server.accept();
  bb::ControllerBlackboard ctl(cfg.blackboard);
  std::vector<std::string> before;
  server.cycle(1);
  ctl.report_ready();
  ASSERT_TRUE(server.await_done(3000ms, before));

  // Someone writes a million commands' worth of index into the queue.
  RawSegment raw(cfg.blackboard);
  reinterpret_cast<std::atomic<std::uint32_t>&>((*raw).commands).fetch_add(1'000'000);
  const auto t0 = std::chrono::steady_clock::now();
  server.cycle(2);
  bool bye = false;
  for (auto text = server.receive(2000ms); text; text = server.receive(500ms)) {
    if (*text == "(bye)") bye = true;
  }
  for (int i = 0; i < 200 && !ended; ++i) std::this_thread::sleep_for(10ms);
  const auto took = std::chrono::steady_clock::now() - t0;
  stop = true;
  body.join();
  EXPECT_TRUE(bye) << "the body did not say (bye)";
  ASSERT_TRUE(error.has_value()) << "the body went on with a corrupt blackboard";
  EXPECT_EQ(*error, bb::ErrorKind::kCorrupt);
  EXPECT_LT(took, 3s);
}

}  // namespace
