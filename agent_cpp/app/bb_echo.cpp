// icp_bb_echo: a blackboard body without a soccer server, for the Prolog
// tests and the round-trip benchmark. It creates the segment, answers each
// command with `started` and `done`, except ability "ping" (done only, for
// the round-trip benchmark), "fail" (failed with
// reason asked_to_fail), "hold" (started only: it keeps running) and
// "flood" (done, then N = first parameter extra cycle events at once) and
// "events" (done, then playmode kick_off_own, pass_received 9 and
// ball_kicked by opponent 5), and
// publishes a synthetic world every --period-ms (cycle k: ball at (k, 0)
// rolling with (1, 0.5), self = teammate --unum at (-k, 1), opponent
// goalie 5 at (10, -3)). It publishes the basic agent's ability table (less
// the abilities named by --without-ability), so that controllers check
// themselves against the real declarations.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "icp/protocol/command_line.hpp"
#include "icp/agent/ability_table.hpp"
#include "icp/agent/blackboard/body_blackboard.hpp"
#include "icp/agent/blackboard/error.hpp"

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

icp::agent::bb::WorldSnapshot synthetic_world(std::int64_t k, int unum) {
  icp::agent::bb::WorldSnapshot w;
  w.cycle = k;
  w.side = 1;
  w.unum = unum;
  w.score_own = 1;
  w.score_opp = 0;
  std::snprintf(w.playmode, sizeof w.playmode, "%s", "play_on");
  w.ball_valid = 1;
  w.ball_x = static_cast<double>(k);
  w.ball_vx = 1.0;
  w.ball_vy = 0.5;
  w.num_players = 2;
  w.self_index = 0;
  auto& self = w.players[0];
  self.unum = unum;
  self.own_team = 1;
  self.x = -static_cast<double>(k);
  self.y = 1.0;
  self.body = 90.0;
  self.kickable = 1;
  self.ball_owner = 1;
  auto& opp = w.players[1];
  opp.unum = 5;
  opp.own_team = 0;
  opp.x = 10.0;
  opp.y = -3.0;
  opp.vx = 0.2;
  opp.body = -45.0;
  opp.goalie = 1;
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Blackboard echo body (tests and benchmark)"};
  std::string name = "/icp_bb_echo";
  int period_ms = 0;
  int unum = 7;
  app.add_option("--blackboard", name, "segment name");
  app.add_option("--period-ms", period_ms, "publish a synthetic world every N ms (0: never)");
  app.add_option("--unum", unum, "own uniform number in the synthetic world");
  int fake_version = 0;
  app.add_option("--fake-layout-version", fake_version,
                 "write this layout version into the header (to test refusal)");
  std::vector<std::string> without;
  app.add_option("--without-ability", without, "leave this ability out of the published table");
  if (const auto code = icp::protocol::parse_command_line(app, argc, argv)) return *code;
  std::vector<icp::agent::bb::AbilityDecl> abilities = icp::agent::ability_decls();
  std::erase_if(abilities, [&](const icp::agent::bb::AbilityDecl& d) {
    return std::find(without.begin(), without.end(), std::string(d.name)) != without.end();
  });

  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  try {
    icp::agent::bb::BodyBlackboard bb(name, abilities);
    if (fake_version != 0)
      bb.segment().header.layout_version = static_cast<std::uint32_t>(fake_version);
    std::printf("icp_bb_echo ready %s\n", name.c_str());
    std::fflush(stdout);
    using clock = std::chrono::steady_clock;
    auto next_world = clock::now();
    std::int64_t cycle = 0;
    while (!g_stop) {
      bb.wait_command(5'000'000);
      while (auto c = bb.pop_command()) {
        using icp::agent::bb::Event;
        Event e;
        e.id = c->id;
        e.cycle = cycle;
        std::memcpy(e.text, c->ability, sizeof e.text);
        if (std::strcmp(c->ability, "ping") == 0) {
          e.kind = Event::kDone;
          bb.push_event(e);
          continue;
        }
        e.kind = Event::kStarted;
        bb.push_event(e);
        if (std::strcmp(c->ability, "hold") == 0) continue;
        if (std::strcmp(c->ability, "fail") == 0) {
          e.kind = Event::kFailed;
          std::snprintf(e.reason, sizeof e.reason, "%s", "asked_to_fail");
        } else {
          e.kind = Event::kDone;
        }
        bb.push_event(e);
        if (std::strcmp(c->ability, "events") == 0) {
          Event f;
          f.cycle = cycle;
          f.kind = Event::kPlaymode;
          std::snprintf(f.text, sizeof f.text, "%s", "kick_off_own");
          bb.push_event(f);
          f.kind = Event::kPassReceived;
          f.player = 9;
          bb.push_event(f);
          f.kind = Event::kBallKicked;
          f.player = -5;
          bb.push_event(f);
        }
        if (std::strcmp(c->ability, "flood") == 0) {
          Event f;
          f.kind = Event::kCycle;
          for (int i = 0; i < static_cast<int>(c->params[0].x); ++i) {
            f.cycle = i;
            bb.push_event(f);
          }
        }
      }
      if (period_ms > 0 && clock::now() >= next_world) {
        next_world += std::chrono::milliseconds(period_ms);
        ++cycle;
        bb.publish(synthetic_world(cycle, unum));
        icp::agent::bb::Event e;
        e.kind = icp::agent::bb::Event::kCycle;
        e.cycle = cycle;
        bb.push_event(e);
      }
    }
  } catch (const icp::agent::bb::BlackboardError& e) {
    std::fprintf(stderr, "icp_bb_echo: %s\n", e.what());
    return 1;
  }
  return 0;
}
