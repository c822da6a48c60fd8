// The blackboard across processes: header refusal, seqlock, both queues,
// liveness after SIGKILL of either side, restart detection.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <functional>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "icp/agent/blackboard/body_blackboard.hpp"
#include "icp/agent/blackboard/controller_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"

using namespace icp::agent::bb;

namespace {

std::string unique_name(const char* what) {
  static int n = 0;
  return "/icp_bb_test_" + std::to_string(getpid()) + "_" + what + "_" + std::to_string(n++);
}

/// A pipe to tell the parent that the child reached a point.
struct Signal {
  int fds[2];
  Signal() { EXPECT_EQ(pipe(fds), 0); }
  ~Signal() {
    close(fds[0]);
    close(fds[1]);
  }
  void post() {
    char c = 1;
    (void)!write(fds[1], &c, 1);
  }
  void await() {
    char c;
    (void)!read(fds[0], &c, 1);
  }
};

int wait_child(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

Event numbered_event(std::uint64_t i) {
  Event e;
  e.kind = Event::kDone;
  e.id = i;
  e.cycle = static_cast<std::int64_t>(i * 3);
  std::snprintf(e.text, sizeof e.text, "a%llu", static_cast<unsigned long long>(i));
  return e;
}

}  // namespace

TEST(BlackboardHeader, FreshSegmentIsOwnerOnly) {
  const auto name = unique_name("perm");
  BodyBlackboard body(name);
  struct stat st {};
  ASSERT_EQ(stat(("/dev/shm" + name).c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(body.generation(), 1u);
}

TEST(BlackboardAbilities, ControllerReadsTheBodysTable) {
  const auto name = unique_name("abil");
  AbilityDecl d;
  std::snprintf(d.name, sizeof d.name, "%s", "kickTo");
  d.num_params = 2;
  d.types[0] = ParamType::kPoint;
  d.types[1] = ParamType::kNumber;
  std::snprintf(d.ends, sizeof d.ends, "%s", "ball_away");
  const AbilityDecl rows[] = {d};
  BodyBlackboard body(name, rows);
  ControllerBlackboard ctl(name);
  const auto got = ctl.abilities();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_STREQ(got[0].name, "kickTo");
  EXPECT_EQ(got[0].num_params, 2u);
  EXPECT_EQ(got[0].types[0], ParamType::kPoint);
  EXPECT_EQ(got[0].types[1], ParamType::kNumber);
  EXPECT_STREQ(got[0].ends, "ball_away");
}

TEST(BlackboardAbilities, NoTableIsEmptyAndTooLargeIsRefused) {
  const auto name = unique_name("abil0");
  {
    BodyBlackboard body(name);
    ControllerBlackboard ctl(name);
    EXPECT_TRUE(ctl.abilities().empty());
  }
  std::vector<AbilityDecl> many(kMaxAbilities + 1);
  EXPECT_THROW(BodyBlackboard b(unique_name("abil1"), many), BlackboardError);
}

TEST(BlackboardHeader, ControllerRefusesOtherLayoutVersion) {
  const auto name = unique_name("ver");
  BodyBlackboard body(name);
  body.segment().header.layout_version = kLayoutVersion + 98;
  try {
    ControllerBlackboard c(name);
    FAIL() << "opened a blackboard of another layout version";
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kVersionMismatch);
    const std::string msg = e.what();
    EXPECT_NE(
        msg.find("layout version " + std::to_string(kLayoutVersion + 98) + " (written by the body"),
        std::string::npos)
        << msg;
    EXPECT_NE(msg.find("controller (foreign library) speaks layout version " +
                       std::to_string(kLayoutVersion)),
              std::string::npos)
        << msg;
  }
}

TEST(BlackboardHeader, ControllerRefusesOtherSizes) {
  const auto name = unique_name("size");
  BodyBlackboard body(name);
  body.segment().header.event_size += 8;
  try {
    ControllerBlackboard c(name);
    FAIL() << "opened a blackboard with another event size";
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kVersionMismatch);
    EXPECT_NE(std::string(e.what()).find("the event size is " + std::to_string(sizeof(Event) + 8)),
              std::string::npos)
        << e.what();
  }
}

TEST(BlackboardHeader, ControllerRefusesForeignSegmentAndMissingOne) {
  const auto name = unique_name("foreign");
  const int fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(ftruncate(fd, sizeof(Segment)), 0);
  void* p = mmap(nullptr, sizeof(Segment), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  std::memset(p, 0x5a, 64);
  munmap(p, sizeof(Segment));
  close(fd);
  try {
    ControllerBlackboard c(name);
    FAIL();
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNotABlackboard);
  }
  // A body does not clobber it either.
  EXPECT_THROW(BodyBlackboard b(name), BlackboardError);
  shm_unlink(name.c_str());
  try {
    ControllerBlackboard c(name);
    FAIL();
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNotFound);
  }
}

TEST(BlackboardHeader, RestartingBodyRefusesOtherLayout) {
  const auto name = unique_name("bodyver");
  Signal ready;
  const pid_t child = fork();
  if (child == 0) {
    BodyBlackboard body(name);
    body.segment().header.layout_version = kLayoutVersion + 1;
    ready.post();
    pause();
    _exit(0);
  }
  ready.await();
  kill(child, SIGKILL);
  wait_child(child);
  try {
    BodyBlackboard b(name);
    FAIL();
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kVersionMismatch);
    EXPECT_NE(std::string(e.what()).find("written by an earlier body), but this body speaks"),
              std::string::npos)
        << e.what();
  }
  shm_unlink(name.c_str());
}

TEST(BlackboardWorld, NoTornReadsUnderAWriterInAnotherProcess) {
  const auto name = unique_name("torn");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  // The writer runs until the reader has seen enough different snapshots.
  auto* stop =
      static_cast<std::atomic<int>*>(mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE,
                                          MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  new (stop) std::atomic<int>(0);
  const pid_t child = fork();
  if (child == 0) {
    // Every field of snapshot k is a function of k.
    WorldSnapshot w;
    for (std::int64_t k = 1; stop->load() == 0; ++k) {
      w.cycle = k;
      w.ball_x = static_cast<double>(k);
      w.ball_vy = -static_cast<double>(k);
      w.score_own = static_cast<std::int32_t>(k);
      for (auto& p : w.players) {
        p.x = static_cast<double>(k);
        p.unum = static_cast<std::int32_t>(k);
        p.stamina = 2.0 * static_cast<double>(k);
      }
      body.publish(w);
    }
    _exit(0);
  }
  std::int64_t last = 0;
  int distinct = 0;
  bool torn = false;
  for (long reads = 0; reads < 20'000'000 && distinct < 200 && !torn; ++reads) {
    const WorldSnapshot w = ctl.world();
    const auto k = w.cycle;
    if (k <= 0) continue;
    bool ok = w.ball_x == k && w.ball_vy == -k && w.score_own == k;
    for (const auto& p : w.players) ok = ok && p.x == k && p.unum == k && p.stamina == 2.0 * k;
    torn = !ok;
    EXPECT_GE(k, last);
    if (k != last) ++distinct;
    last = k;
  }
  stop->store(1);
  EXPECT_EQ(WEXITSTATUS(wait_child(child)), 0);
  munmap(stop, sizeof(std::atomic<int>));
  EXPECT_FALSE(torn);
  EXPECT_GE(distinct, 200);  // reads and writes really overlapped
}

TEST(BlackboardQueues, EventsCrossProcessesInOrderNoneLost) {
  const auto name = unique_name("events");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  constexpr std::uint64_t kN = 20000;
  const pid_t child = fork();
  if (child == 0) {
    for (std::uint64_t i = 1; i <= kN; ++i)
      while (!body.push_event(numbered_event(i))) usleep(50);
    _exit(0);
  }
  std::uint64_t next = 1;
  while (next <= kN) {
    if (!ctl.wait_event(50'000'000)) continue;
    while (auto e = ctl.pop_event()) {
      ASSERT_EQ(e->id, next);
      ASSERT_EQ(e->cycle, static_cast<std::int64_t>(next * 3));
      char want[32];
      std::snprintf(want, sizeof want, "a%llu", static_cast<unsigned long long>(next));
      ASSERT_STREQ(e->text, want);
      ++next;
    }
  }
  EXPECT_EQ(wait_child(child), 0);
  EXPECT_FALSE(ctl.pop_event().has_value());
}

TEST(BlackboardQueues, CommandsCrossProcessesInOrderAndAreEchoed) {
  const auto name = unique_name("cmds");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  constexpr std::uint64_t kN = 5000;
  const pid_t child = fork();
  if (child == 0) {
    std::uint64_t expect = 1;
    while (expect <= kN) {
      body.wait_command(20'000'000);
      while (auto c = body.pop_command()) {
        if (c->id != expect || c->params[0].x != static_cast<double>(expect)) _exit(3);
        Event e;
        e.kind = Event::kDone;
        e.id = c->id;
        while (!body.push_event(e)) usleep(10);
        ++expect;
      }
    }
    _exit(0);
  }
  std::uint64_t sent = 0, received = 0;
  while (received < kN) {
    while (sent < kN) {
      Command c;
      c.id = sent + 1;
      c.num_params = 1;
      c.params[0].kind = Param::kFloat;
      c.params[0].x = static_cast<double>(sent + 1);
      std::strcpy(c.ability, "dash");
      if (!ctl.send(c)) break;
      ++sent;
    }
    ctl.wait_event(20'000'000);
    while (auto e = ctl.pop_event()) {
      ASSERT_EQ(e->id, received + 1);
      ++received;
    }
  }
  EXPECT_EQ(WEXITSTATUS(wait_child(child)), 0);
}

TEST(BlackboardQueues, OverflowIsRefusedAndCounted) {
  const auto name = unique_name("overflow");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  const std::uint32_t n = kEventCapacity + 44;
  std::uint32_t accepted = 0;
  for (std::uint32_t i = 1; i <= n; ++i) accepted += body.push_event(numbered_event(i)) ? 1 : 0;
  EXPECT_EQ(accepted, kEventCapacity);
  EXPECT_EQ(ctl.event_overflows(), 44u);
  std::uint64_t next = 1;
  while (auto e = ctl.pop_event()) EXPECT_EQ(e->id, next++);
  EXPECT_EQ(next, kEventCapacity + 1u);

  Command c;
  std::uint32_t sent = 0;
  for (std::uint32_t i = 0; i < kCommandCapacity + 5; ++i) sent += ctl.send(c) ? 1 : 0;
  EXPECT_EQ(sent, kCommandCapacity);
}

TEST(BlackboardQueues, ABatchGoesInAtOnceAndWhatDoesNotFitIsCounted) {
  const auto name = unique_name("batch");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  for (std::uint32_t i = 1; i <= kEventCapacity - 3; ++i) body.push_event(numbered_event(i));
  std::vector<Event> batch;
  for (std::uint64_t i = 1001; i <= 1005; ++i) batch.push_back(numbered_event(i));
  EXPECT_EQ(body.push_events(batch), 3u);
  EXPECT_EQ(ctl.event_overflows(), 2u);
  std::vector<std::uint64_t> ids;
  while (auto e = ctl.pop_event()) ids.push_back(e->id);
  ASSERT_EQ(ids.size(), kEventCapacity);
  EXPECT_EQ(ids[kEventCapacity - 3], 1001u);
  EXPECT_EQ(ids.back(), 1003u);
  EXPECT_EQ(body.push_events(batch), 5u);
}

TEST(BlackboardQueues, WaitTimesOutWithoutEvents) {
  const auto name = unique_name("timeout");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  EXPECT_FALSE(ctl.wait_event(5'000'000));
  body.push_event(numbered_event(7));
  EXPECT_TRUE(ctl.wait_event(5'000'000));
}

TEST(BlackboardLiveness, ControllerSeesBodyKilled) {
  const auto name = unique_name("bodykill");
  Signal ready;
  const pid_t child = fork();
  if (child == 0) {
    BodyBlackboard body(name);
    ready.post();
    pause();
    _exit(0);
  }
  ready.await();
  ControllerBlackboard ctl(name);
  EXPECT_EQ(ctl.body().state, PeerState::kAttached);
  EXPECT_EQ(ctl.body().generation, 1u);
  kill(child, SIGKILL);
  wait_child(child);
  // The first probe after the death sees it, and every later one too.
  EXPECT_EQ(ctl.body().state, PeerState::kDied);
  EXPECT_EQ(ctl.body().state, PeerState::kDied);

  // A restarted body takes over the segment with the next generation.
  Signal again;
  const pid_t child2 = fork();
  if (child2 == 0) {
    BodyBlackboard body(name);
    again.post();
    pause();
    _exit(0);
  }
  again.await();
  const PeerStatus s = ctl.body();
  EXPECT_EQ(s.state, PeerState::kAttached);
  EXPECT_EQ(s.generation, 2u);
  EXPECT_EQ(s.pid, child2);
  kill(child2, SIGTERM);
  wait_child(child2);
  shm_unlink(name.c_str());
}

TEST(BlackboardLiveness, ControllerSeesBodyExitCleanly) {
  const auto name = unique_name("bodyexit");
  auto body = std::make_unique<BodyBlackboard>(name);
  ControllerBlackboard ctl(name);
  body.reset();
  EXPECT_EQ(ctl.body().state, PeerState::kAbsent);
}

// A constructor that threw after locking the body's robust mutex left it on
// this thread's robust list with its segment unmapped: the next robust lock
// or unlock of the thread walked into unmapped memory (SIGSEGV; the whole
// test binary crashed in one process, ctest's one process per test hid it).
// The same goes for a controller that skipped its unlock (issue 17 item 5).
TEST(BlackboardLiveness, AFailedOpenLeavesNoRobustLockBehind) {
  std::vector<AbilityDecl> many(kMaxAbilities + 1);
  EXPECT_THROW(BodyBlackboard b(unique_name("lockleak"), many), BlackboardError);
  const auto name = unique_name("lockleak2");
  {
    BodyBlackboard first(name);
    EXPECT_THROW(BodyBlackboard again(name, many), BlackboardError);  // takes over, then fails
  }
  for (int k = 0; k < 3; ++k) {
    const auto n = unique_name("afterleak");
    auto body = std::make_unique<BodyBlackboard>(n);
    ControllerBlackboard ctl(n);
    EXPECT_EQ(ctl.body().state, PeerState::kAttached);
    body.reset();
    EXPECT_EQ(ctl.body().state, PeerState::kAbsent);
  }
}

TEST(BlackboardLiveness, BodySeesControllerKilledAndNewOne) {
  const auto name = unique_name("ctlkill");
  BodyBlackboard body(name);
  EXPECT_EQ(body.controller().state, PeerState::kAbsent);
  Signal ready;
  const pid_t child = fork();
  if (child == 0) {
    ControllerBlackboard ctl(name);
    Command c;
    c.id = 1;
    ctl.send(c);
    ready.post();
    pause();
    _exit(0);
  }
  ready.await();
  EXPECT_EQ(body.controller().state, PeerState::kAttached);
  kill(child, SIGKILL);
  wait_child(child);
  EXPECT_EQ(body.controller().state, PeerState::kDied);
  EXPECT_EQ(body.controller().state, PeerState::kDied);
  {
    // A new controller: the dead one's pending command is dropped.
    ControllerBlackboard ctl(name);
    EXPECT_EQ(ctl.generation(), 2u);
    EXPECT_EQ(body.controller().state, PeerState::kAttached);
    EXPECT_FALSE(body.pop_command().has_value());
    Command c;
    c.id = 2;
    ctl.send(c);
    auto got = body.pop_command();
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->id, 2u);
    // Only one controller at a time: another process is refused.
    const pid_t other = fork();
    if (other == 0) {
      try {
        ControllerBlackboard second(name);
      } catch (const BlackboardError& e) {
        _exit(e.kind() == ErrorKind::kBusy ? 0 : 2);
      }
      _exit(1);
    }
    EXPECT_EQ(WEXITSTATUS(wait_child(other)), 0);
  }
  EXPECT_EQ(body.controller().state, PeerState::kAbsent);
}

TEST(BlackboardWorld, WriterDeadMidWriteDoesNotHangReaders) {
  const auto name = unique_name("midwrite");
  Signal ready;
  const pid_t child = fork();
  if (child == 0) {
    BodyBlackboard body(name);
    WorldSnapshot w;
    w.cycle = 41;
    body.publish(w);
    // Simulate death in the middle of the next write: the sequence stays odd.
    auto& seq = *reinterpret_cast<std::atomic<std::uint32_t>*>(&body.segment().world);
    seq.fetch_add(1);
    ready.post();
    pause();
    _exit(0);
  }
  ready.await();
  ControllerBlackboard ctl(name);
  kill(child, SIGKILL);
  wait_child(child);
  EXPECT_EQ(ctl.body().state, PeerState::kDied);
  EXPECT_EQ(ctl.world().cycle, -1);  // nothing consistent was read before: the default
  // A restarted body repairs the sequence and publishes again.
  BodyBlackboard body(name);
  WorldSnapshot w;
  w.cycle = 42;
  body.publish(w);
  EXPECT_EQ(ctl.world().cycle, 42);
}

// Issue 17 item 3: a segment squatted or overwritten by someone else.

TEST(BlackboardTrust, AStaleSegmentOthersMayWriteIsRefusedByBodyAndController) {
  const auto name = unique_name("squat");
  Signal ready;
  const pid_t child = fork();
  if (child == 0) {
    BodyBlackboard body(name);
    ready.post();
    pause();
    _exit(0);
  }
  ready.await();
  kill(child, SIGKILL);
  wait_child(child);
  // A well-formed blackboard, left behind, that another user could write.
  const int fd = shm_open(name.c_str(), O_RDWR, 0);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(fchmod(fd, 0666), 0);
  close(fd);
  try {
    BodyBlackboard b(name);
    FAIL() << "a body took over a segment of mode 0666";
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUntrusted);
    EXPECT_NE(std::string(e.what()).find("has mode 0666"), std::string::npos) << e.what();
  }
  try {
    ControllerBlackboard c(name);
    FAIL() << "a controller attached to a segment of mode 0666";
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUntrusted);
  }
  shm_unlink(name.c_str());
}

TEST(BlackboardTrust, ASegmentOfAnotherUserIsRefused) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to give a segment to another user";
  const auto name = unique_name("foreignuser");
  const int fd = shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(ftruncate(fd, sizeof(Segment)), 0);
  ASSERT_EQ(fchown(fd, 65534, 65534), 0);
  close(fd);
  try {
    ControllerBlackboard c(name);
    FAIL() << "a controller attached to another user's segment";
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUntrusted);
    EXPECT_NE(std::string(e.what()).find("is owned by uid 65534"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BodyBlackboard b(name), BlackboardError);
  shm_unlink(name.c_str());
}

namespace {

/// The queue's indices, as another process could write them: head_ first,
/// tail_ on the next cache line (spsc_queue.hpp).
template <class Queue>
std::atomic<std::uint32_t>& head_of(Queue& q) {
  return *reinterpret_cast<std::atomic<std::uint32_t>*>(&q);
}
template <class Queue>
std::atomic<std::uint32_t>& tail_of(Queue& q) {
  return *reinterpret_cast<std::atomic<std::uint32_t>*>(reinterpret_cast<char*>(&q) + 64);
}

void expect_corrupt(const std::function<void()>& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no error for: " << what;
  } catch (const BlackboardError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kCorrupt) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(BlackboardIntegrity, AnOverwrittenSegmentIsAnErrorNotALoop) {
  const auto name = unique_name("corrupt");
  BodyBlackboard body(name);
  ControllerBlackboard ctl(name);
  Segment& seg = body.segment();
  WorldSnapshot w;
  body.publish(w);
  ASSERT_TRUE(ctl.send(Command{}));
  EXPECT_TRUE(body.pop_command());  // intact: works

  auto& head = head_of(seg.commands);
  head.fetch_add(1'000'000);  // a million garbage commands to pop
  expect_corrupt([&] { body.pop_command(); }, "the command queue holds 1000000 commands");
  head.fetch_sub(1'000'000);

  auto& tail = tail_of(seg.commands);
  tail.fetch_add(5);
  expect_corrupt([&] { body.pop_command(); }, "the command queue's read index is");
  tail.fetch_sub(5);

  auto& seq = *reinterpret_cast<std::atomic<std::uint32_t>*>(&seg.world);
  seq.fetch_add(1);  // odd for ever: every reader would spin
  expect_corrupt([&] { body.publish(w); }, "the world's sequence is");
  seq.fetch_sub(1);

  head_of(seg.events).fetch_add(3);
  expect_corrupt([&] { body.push_event(Event{}); }, "the event queue's write index is");
  head_of(seg.events).fetch_sub(3);

  seg.header.layout_version += 1;
  expect_corrupt([&] { body.publish(w); }, "its header no longer describes this layout");
  seg.header.layout_version -= 1;

  __atomic_store_n(&seg.header.magic, 0, __ATOMIC_RELEASE);
  expect_corrupt([&] { body.push_events({}); }, "its magic number was overwritten");
  __atomic_store_n(&seg.header.magic, kMagic, __ATOMIC_RELEASE);

  body.publish(w);  // repaired: no error
  EXPECT_FALSE(body.pop_command().has_value());
}
