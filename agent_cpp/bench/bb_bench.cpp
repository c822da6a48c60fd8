// icp_bb_bench: blackboard round trip C++ controller -> C++ body -> C++
// controller, for comparison with the Prolog path (agent_cpp/bench/
// blackboard_roundtrip.pl). The body runs in a forked child; both block on
// futexes. Prints the statistics and, with --out, one markdown table row.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <vector>

#include "icp/protocol/command_line.hpp"
#include "icp/agent/blackboard/body_blackboard.hpp"
#include "icp/agent/blackboard/controller_blackboard.hpp"

using namespace icp::agent::bb;

int main(int argc, char** argv) {
  CLI::App app{"Blackboard round-trip benchmark (C++ on both sides)"};
  int rounds = 100000;
  std::string out;
  app.add_option("--rounds", rounds, "round trips")->check(CLI::PositiveNumber);
  app.add_option("--out", out, "write a markdown table row to this file");
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;

  const std::string name = "/icp_bb_bench_" + std::to_string(getpid());
  BodyBlackboard body(name);
  const pid_t child = fork();
  if (child == 0) {
    for (;;) {
      body.wait_command(20'000'000);
      while (auto c = body.pop_command()) {
        Event e;
        e.kind = Event::kDone;
        e.id = c->id;
        body.push_event(e);
      }
    }
  }
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(rounds));
  {
    ControllerBlackboard ctl(name);
    const int warm = std::min(10000, rounds / 10);
    for (int i = 0; i < warm + rounds; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      Command c;
      c.id = static_cast<std::uint64_t>(i + 1);
      std::strcpy(c.ability, "ping");
      ctl.send(c);
      for (;;) {
        ctl.wait_event(20'000'000);
        auto e = ctl.pop_event();
        if (e && e->id == c.id) break;
      }
      const auto t1 = std::chrono::steady_clock::now();
      if (i >= warm) us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  std::sort(us.begin(), us.end());
  auto pct = [&](double p) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(p * us.size()))];
  };
  const double mean = std::accumulate(us.begin(), us.end(), 0.0) / static_cast<double>(us.size());
  std::printf("C++ -> C++ -> C++ (ControllerBlackboard), %d round trips\n", rounds);
  std::printf("  median %.2f us   p99 %.2f us   mean %.2f us   max %.1f us\n", pct(0.5), pct(0.99),
              mean, us.back());
  if (!out.empty()) {
    FILE* f = std::fopen(out.c_str(), "w");
    if (f) {
      std::fprintf(f,
                   "| C++ -> C++ -> C++ (ControllerBlackboard, for comparison) | %.2f | %.2f | "
                   "%.2f | %.1f |\n",
                   pct(0.5), pct(0.99), mean, us.back());
      std::fclose(f);
    }
  }
  return 0;
}
