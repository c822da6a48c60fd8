// icp_trainer: sets up a scenario on a soccer server through its trainer
// port and judges its end conditions from the trainer's see_global, so the
// scenarios run on rcssserver too (scripts/rcssserver_check). It speaks
// rcssserver's rules for trainers: one command per datagram, commands to
// the port that answered (init), (eye on) before it gets (think), every
// (think) answered with (done), play_on before players are moved (players
// moved into the opponents' half before the kick-off are sent back).
// Players are the scenario's external ones only (no bots on another server).
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <set>

#include "icp/protocol/command_line.hpp"
#include "icp/protocol/command_printer.hpp"
#include "icp/protocol/server_message_parser.hpp"
#include "icp/protocol/udp_socket.hpp"
#include "icp/sim/scenario_judge.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace protocol = icp::protocol;

struct Link {
  protocol::UdpSocket socket{"127.0.0.1", 0};
  protocol::Endpoint server;
  std::optional<std::string> receive(int timeout_ms) {
    if (!socket.wait_readable(timeout_ms)) return std::nullopt;
    auto d = socket.receive();
    if (!d) return std::nullopt;
    server = d->from;  // the port that answered (init) takes the rest
    std::string t = d->text;
    while (!t.empty() && t.back() == '\0') t.pop_back();
    return t;
  }
  void send(const protocol::TrainerCommand& c) { socket.send_to(server, protocol::format_command(c)); }
  void send(const std::string& text) { socket.send_to(server, text); }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"icp_trainer: a scenario on a soccer server's trainer port"};
  std::string scenario_path, team, out_path, host = "127.0.0.1";
  int port = 6001;
  double timeout_s = 120.0;
  app.add_option("--scenario", scenario_path, "scenario JSON file")->required();
  app.add_option("--team", team, "our team's name (the scenario's left team)")->required();
  app.add_option("--host", host, "server address");
  app.add_option("--port", port, "trainer port");
  app.add_option("--out", out_path, "write the outcome JSON here");
  app.add_option("--timeout", timeout_s, "seconds to wait in all");
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;
  try {
    const icp::sim::Scenario scenario = icp::sim::load_scenario(scenario_path);
    const std::string opponents = scenario.team_names[1].value_or("Opponents");
    Link link;
    link.server = protocol::make_endpoint(host, static_cast<std::uint16_t>(port));
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    link.send(protocol::TrainerInitCmd{19.0});
    std::optional<std::string> m;
    while ((m = link.receive(1000)) && m->rfind("(init ok)", 0) != 0) {
    }
    if (!m) throw std::runtime_error("no (init ok) from the trainer port");
    link.send(protocol::TrainerEarCmd{true});
    link.send(protocol::TrainerEyeCmd{true});
    // Wait for the scenario's external players on the field.
    std::set<int> wanted;
    for (const auto& s : scenario.slots) {
      if (s.external && s.side == 'l') wanted.insert(s.unum);
    }
    icp::sim::ScenarioJudge judge(scenario, team, opponents, 0.3 + 0.085 + 0.7);
    int start = -1;
    std::string outcome;
    int cycle = 0;
    while (outcome.empty()) {
      if (Clock::now() > deadline) throw std::runtime_error("no outcome in time");
      const auto msg = link.receive(2000);
      if (!msg) continue;
      const auto parsed = protocol::parse_server_message(*msg);
      if (!parsed) continue;
      if (const auto* hear = std::get_if<protocol::HearReferee>(&*parsed)) {
        if (start >= 0) judge.heard(hear->message);
      } else if (std::holds_alternative<protocol::Think>(*parsed)) {
        link.send(protocol::TrainerDoneCmd{});
      } else if (const auto* look = std::get_if<protocol::LookReply>(&*parsed)) {
        if (!look->see_global) continue;
        if (start < 0) {
          std::set<int> there;
          for (const auto& p : look->players) {
            if (p.team == team) there.insert(p.unum);
          }
          if (there != wanted) continue;
          // play_on first: rcssserver sends a player placed in the
          // opponents' half before the kick-off back.
          link.send(protocol::TrainerChangeModeCmd{scenario.start_mode});
          for (const auto& s : scenario.slots) {
            if (!s.external || s.side != 'l') continue;
            link.send(protocol::TrainerMovePlayerCmd{team, s.unum, s.pos.x(), s.pos.y(), s.body,
                                                    s.vel.x(), s.vel.y()});
          }
          link.send(protocol::TrainerMoveBallCmd{scenario.ball_pos.x(), scenario.ball_pos.y(), 0.0,
                                                 scenario.ball_vel.x(), scenario.ball_vel.y()});
          start = look->time + 1;  // the first cycle that runs from the set-up
          continue;
        }
        cycle = look->time - start;
        if (cycle < 0) continue;
        if (auto o = judge.seen(*look, cycle)) outcome = *o;
      }
    }
    link.send(protocol::TrainerByeCmd{});
    std::cout << "icp_trainer outcome=" << outcome << " cycle=" << cycle << std::endl;
    if (!out_path.empty()) {
      std::ofstream(out_path) << "{\"scenario\": \"" << scenario.name << "\", \"outcome\": \""
                              << outcome << "\", \"cycle\": " << cycle << "}\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "icp_trainer: " << e.what() << std::endl;
    return 1;
  }
}
