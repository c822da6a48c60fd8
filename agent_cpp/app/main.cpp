// icp_agent: the basic agent of one player (see docs/AGENT.md).
#include <signal.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>

#include "icp/protocol/command_line.hpp"
#include "icp/agent/basic_agent.hpp"
#include "icp/agent/blackboard/error.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ICPGolog basic agent: soccer server client with a shared-memory blackboard"};
  icp::agent::AgentConfig cfg;
  std::string level = "info";
  app.add_option("--team", cfg.team, "team name")->required();
  app.add_option("--unum", cfg.unum,
                 "uniform number (expected from the server; names the blackboard)")
      ->required()
      ->check(CLI::Range(1, 11));
  app.add_flag("--goalie", cfg.goalie, "connect as the goalie");
  app.add_flag("--reconnect", cfg.reconnect, "take over player UNUM with (reconnect TEAM UNUM)");
  app.add_option("--host", cfg.host, "soccer server host")->capture_default_str();
  app.add_option("--port", cfg.port, "soccer server player port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  app.add_option("--blackboard", cfg.blackboard,
                 "shared-memory segment name (default /icp_bb_<team>_<unum>)");
  app.add_option("--log-level", level, "error, warn, info or debug")
      ->capture_default_str()
      ->check(CLI::IsMember({"error", "warn", "info", "debug"}));
  app.add_flag("--sync", cfg.sync, "synchronous mode: act on (think), answer (done)");
  app.add_option("--server-timeout", cfg.server_timeout_s,
                 "seconds of server silence before exiting")
      ->capture_default_str();
  app.add_option("--ball-filter", cfg.ball_filter,
                 "1 = use full state as is; <1 blends with the prediction")
      ->capture_default_str()
      ->check(CLI::Range(0.05, 1.0));
  app.add_option("--await-controller", cfg.await_controller_s,
                 "seconds to wait for a controller to attach before connecting")
      ->capture_default_str();
  app.add_option("--wait-controller-ms", cfg.wait_controller_ms,
                 "sync mode: wait up to N ms each cycle for the controller to go idle (lockstep)")
      ->capture_default_str();
  app.add_option("--formation", cfg.formation,
                 "formation file (JSON, docs/AGENT.md): moveToStratPos uses it, and without a "
                 "controller the body plays by it")
      ->check(CLI::ExistingFile);
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;

  icp::agent::Logger::Level lv = icp::agent::Logger::kInfo;
  icp::agent::Logger::parse_level(level, lv);
  icp::agent::Logger log(lv, "icp_agent " + cfg.team + " " + std::to_string(cfg.unum));

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    icp::agent::BasicAgent agent(cfg, log);
    if (!agent.connect(g_stop)) {
      log.log(icp::agent::Logger::kInfo, "stopped before the game");
      return 0;
    }
    return agent.run(g_stop);  // the blackboard is removed when `agent` goes
  } catch (const icp::agent::FormationError& e) {
    log.log(icp::agent::Logger::kError, "{}", e.what());
    return 1;
  } catch (const icp::agent::bb::BlackboardError& e) {
    log.log(icp::agent::Logger::kError, "{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log.log(icp::agent::Logger::kError, "{}", e.what());
    return 1;
  }
}
