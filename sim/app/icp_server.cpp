// icp_server: the soccer server (rcssserver player protocol, Box2D physics).
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "icp/protocol/command_line.hpp"
#include "icp/sim/server.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icp_server: a soccer server speaking rcssserver's player protocol"};
  icp::sim::ServerOptions opt;
  std::string scenario_path;
  std::string noise;  // empty: the scenario's "noise" parameter, else on
  int port = 6000;
  int trainer_port = 6001;
  app.add_option("--port", port, "player UDP port (0: any free port)")->check(CLI::Range(0, 65535));
  app.add_option("--trainer-port", trainer_port, "trainer UDP port (0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--host", opt.host, "IPv4 address to bind (default loopback)");
  app.add_flag("--sync", opt.sync, "synchronous mode: next cycle when every client sent (done)");
  app.add_option("--scenario", scenario_path, "scenario JSON file (default: free play)");
  app.add_option("--seed", opt.seed, "random seed for the noise");
  app.add_option("--noise", noise, "motion, kick and turn noise (default: on, or the scenario's)")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--log-dir", opt.log_dir, "directory for the game log (.rcg) and outcome (.json)");
  app.add_option("--log-name", opt.log_name, "base name of the log files (default SCENARIO-SEED)");
  app.add_option("--max-cycles", opt.max_cycles,
                 "end the run after N cycles (outcome cycle_limit)");
  app.add_option("--wait-clients", opt.wait_clients,
                 "clients to wait for before cycle 0 (default: every external slot)");
  app.add_option("--connect-timeout", opt.connect_timeout_ms,
                 "milliseconds to wait for them (then outcome missing_clients)");
  int auto_kick_off = -1;
  app.add_option("--auto-kick-off", auto_kick_off,
                 "before_kick_off: the referee kicks off at this cycle (0: only the trainer)");
  std::string see = "off";
  app.add_option("--see", see, "also send (see ...) messages every cycle")
      ->check(CLI::IsMember({"on", "off"}));
  std::string playmode_at;
  app.add_option("--playmode-at", playmode_at,
                 "CYCLE:MODE,...: change the play mode after these cycles (as a trainer would)");
  app.add_flag("--quiet", opt.quiet, "no diagnostics on stderr, no outcome line");
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;
  opt.player_port = static_cast<std::uint16_t>(port);
  opt.see = see == "on";
  opt.trainer_port = static_cast<std::uint16_t>(trainer_port);

  try {
    opt.mode_changes = icp::sim::parse_mode_changes(playmode_at);
    icp::protocol::ServerParams params;
    icp::sim::Scenario scenario;
    if (scenario_path.empty()) {
      scenario = icp::sim::free_play_scenario();
      if (opt.wait_clients < 0) opt.wait_clients = 0;
    } else {
      scenario = icp::sim::load_scenario(scenario_path);
    }
    icp::sim::apply_param_overrides(scenario, params);
    if (auto_kick_off >= 0) scenario.auto_kick_off = auto_kick_off;
    if (!noise.empty()) params.noise = noise == "on";

    icp::sim::Server server(opt, params, std::move(scenario));
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::cout << "icp_server listening player=" << server.player_port()
              << " trainer=" << server.trainer_port() << std::endl;
    return server.run(g_stop);
  } catch (const std::exception& e) {
    std::cerr << "icp_server: " << e.what() << "\n";
    return 1;
  }
}
