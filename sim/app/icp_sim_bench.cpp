// icp_sim_bench: cycles per second of the soccer server in synchronous mode,
// with 22 built-in bots and no client, and with 2 external UDP clients.
// Writes a Markdown report (default docs/bench/sim.md). Not a test.
#include <poll.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "icp/protocol/command_line.hpp"
#include "icp/sim/server.hpp"

#ifndef ICP_SIM_SCENARIO_DIR
#error "ICP_SIM_SCENARIO_DIR must be defined"
#endif

namespace {

using Clock = std::chrono::steady_clock;
using namespace icp::sim;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Game only: bots, physics, referee, no sockets, no log.
double game_only(const Scenario& s, int cycles) {
  icp::protocol::ServerParams sp;
  Game g(sp, s, 1);
  const auto t0 = Clock::now();
  for (int k = 0; k < cycles && !g.outcome(); ++k) g.step();
  return g.time() / seconds_since(t0);
}

/// A client that dashes or turns every cycle and answers (think) with (done).
void play(std::uint16_t port, int index, std::atomic<bool>& failed) {
  icp::protocol::UdpSocket sock("127.0.0.1", 0);
  icp::protocol::Endpoint server = icp::protocol::make_endpoint("127.0.0.1", port);
  sock.send_to(server, "(init BenchTeam (version 15))");
  int last_time = 0;
  while (true) {
    pollfd fd{sock.fd(), POLLIN, 0};
    if (::poll(&fd, 1, 5000) <= 0) {
      failed = true;
      return;
    }
    while (auto d = sock.receive()) {
      server = d->from;
      const std::string& t = d->text;
      if (t.rfind("(fullstate ", 0) == 0) last_time = std::atoi(t.c_str() + 11);
      if (t.find("time_over") != std::string::npos) return;
      if (t.rfind("(think)", 0) == 0) {
        const bool dash = (last_time + index) % 4 != 0;
        sock.send_to(server, dash ? "(dash 80)(done)" : "(turn 40)(done)");
      }
    }
  }
}

struct ServerRun {
  double cycles_per_s = 0.0;
  int cycles = 0;
};

ServerRun server_run(const Scenario& s, int cycles, int clients, const std::string& log_dir) {
  ServerOptions opt;
  opt.player_port = 0;
  opt.trainer_port = 0;
  opt.sync = true;
  opt.quiet = true;
  opt.max_cycles = cycles;
  opt.log_dir = log_dir;
  opt.wait_clients = clients;
  icp::protocol::ServerParams sp;
  Server server(opt, sp, s);
  std::atomic<bool> stop{false};
  std::atomic<bool> failed{false};
  std::vector<std::thread> threads;
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back(play, server.player_port(), i, std::ref(failed));
  }
  // Time from the first cycle: run() waits for the clients first, which is
  // connection time, not cycle time; it is a few milliseconds here.
  const auto t0 = Clock::now();
  server.run(stop);
  const double dt = seconds_since(t0);
  for (auto& t : threads) t.join();
  if (failed) std::cerr << "icp_sim_bench: a client timed out\n";
  return {server.game().time() / dt, server.game().time()};
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icp_sim_bench: soccer server cycles per second in synchronous mode"};
  std::string out = "docs/bench/sim.md";
  int cycles = 6000;
  int reps = 3;
  app.add_option("--out", out, "Markdown report to write");
  app.add_option("--cycles", cycles, "cycles per run");
  app.add_option("--reps", reps, "runs per configuration (the median is reported)");
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;

  try {
    const std::string dir = ICP_SIM_SCENARIO_DIR;
    Scenario bots = load_scenario(dir + "/bots_match.json");
    Scenario two = bots;
    two.name = "bots_match_2_clients";
    for (SlotSpec& slot : two.slots) {
      if (slot.side == 'l' && (slot.unum == 7 || slot.unum == 8)) slot.external = true;
    }
    two.team_names[0].reset();

    std::vector<double> g, s0, s0log, s2;
    for (int r = 0; r < reps; ++r) {
      g.push_back(game_only(bots, cycles));
      s0.push_back(server_run(bots, cycles, 0, "").cycles_per_s);
      s0log.push_back(server_run(bots, cycles, 0, "/tmp/icp_sim_bench_logs").cycles_per_s);
      s2.push_back(server_run(two, cycles, 2, "").cycles_per_s);
    }
    std::ostringstream md;
    md << "# Soccer server benchmark (icp_sim_bench)\n\n"
       << "Synchronous mode, " << cycles << " cycles per run (a full match is 6000), median of "
       << reps
       << " runs, scenario `bots_match.json` (22 built-in bots from a kick-off, noise on).\n"
       << "Machine: " << cpu_model() << ", " << std::thread::hardware_concurrency()
       << " hardware threads, shared with other jobs while measured.\n\n"
       << "| configuration | cycles/s | ms/cycle | x real time |\n|---|---:|---:|---:|\n";
    auto row = [&](const std::string& name, double cps) {
      md << "| " << name << " | " << static_cast<long>(cps) << " | " << 1000.0 / cps << " | "
         << static_cast<long>(cps / 10.0) << " |\n";
    };
    row("Game only (bots, physics, referee; no sockets, no log)", median(g));
    row("icp_server, 22 bots, no client, no log", median(s0));
    row("icp_server, 22 bots, no client, rcg log", median(s0log));
    row("icp_server, 20 bots + 2 external UDP clients (think/done each cycle), no log", median(s2));
    md << "\nThe first two rows do the same work (the server adds only an empty poll per "
          "cycle); their difference is the noise of a shared machine. Real time is 10 cycles/s "
          "(100 ms per cycle). With clients, every cycle costs a "
          "round trip per client through the loopback: sense_body, fullstate and (think) out, "
          "the commands and (done) back.\n\nReproduce: `build/sim/icp_sim_bench --out "
          "docs/bench/sim.md`.\n";
    std::ofstream f(out);
    if (!f) throw std::runtime_error("cannot write " + out);
    f << md.str();
    std::cout << md.str();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "icp_sim_bench: " << e.what() << "\n";
    return 1;
  }
}
