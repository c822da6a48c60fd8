#include "icp/sim/game_log.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "icp/protocol/param_messages.hpp"

namespace icp::sim {
namespace {

std::string team_or_null(const std::string& name) { return name.empty() ? "null" : name; }

std::string hex_state(unsigned flags) {
  if (flags == 0) return "0";
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", flags);
  return buf;
}

}  // namespace

std::string format_show(const Game& game) {
  // fmt's {:g} prints as %g (6 significant digits), like rcssserver's streams.
  const World& w = game.world();
  const auto& score = game.referee().score();
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  const auto r4 = [](double v) { return std::round(v / 1e-4) * 1e-4 + 0.0; };
  const auto r3 = [](double v) { return std::round(v / 1e-3) * 1e-3 + 0.0; };
  fmt::format_to(it, "(show {} (pm {}) (tm {} {} {} {})", game.time(),
                 static_cast<int>(game.play_mode()), team_or_null(game.team_name('l')),
                 team_or_null(game.team_name('r')), score[0], score[1]);
  const BallState& b = w.ball();
  fmt::format_to(it, " ((b) {:g} {:g} {:g} {:g})", r4(b.pos.x()), r4(b.pos.y()), r4(b.vel.x()),
                 r4(b.vel.y()));
  // Every slot of both teams, l 1..11 then r 1..11, as rcssserver writes them:
  // monitors and librcsc's readers want all 22. A slot the scenario has no
  // player for is written as rcssserver writes a player no client holds:
  // state 0, parked at (-3 UNUM, -37) (right: (3 UNUM, -37)).
  for (const char side : {'l', 'r'}) {
    for (int unum = 1; unum <= 11; ++unum) {
      const PlayerState* found = nullptr;
      for (const PlayerState& q : w.players()) {
        if (q.side == side && q.unum == unum) found = &q;
      }
      PlayerState parked;
      if (!found) {
        parked.side = side;
        parked.unum = unum;
        parked.enabled = false;
        parked.pos = {(side == 'l' ? -3.0 : 3.0) * unum, -37.0};
        parked.body = 0.0;
        parked.stamina = game.params().stamina_max;
        parked.capacity = game.params().stamina_capacity;
      }
      const PlayerState& p = found ? *found : parked;
      const CommandCounts& c = p.counts;
      fmt::format_to(it, " (({} {}) 0 {} {:g} {:g} {:g} {:g} {:g} {:g}", p.side, p.unum,
                     hex_state(p.enabled ? p.flags : 0u), r4(p.pos.x()), r4(p.pos.y()),
                     r4(p.vel.x()), r4(p.vel.y()), r3(p.body), r3(p.neck));
      fmt::format_to(it, " (v {} {}) (s {:g} {:g} {:g} {:g})", p.high_quality ? 'h' : 'l',
                     p.view_width == 0   ? 60
                     : p.view_width == 2 ? 180
                                         : 90,
                     r3(p.stamina), r4(p.effort), r4(p.recovery), r3(p.capacity));
      fmt::format_to(it, " (c {} {} {} {} {} {} {} {} {} 0 0))", c.kick, c.dash, c.turn, c.catch_,
                     c.move, c.turn_neck, c.change_view, c.say, c.tackle);
    }
  }
  out.push_back(')');
  return fmt::to_string(out);
}

GameLog::GameLog(const std::string& path, const protocol::ServerParams& params, bool sync_mode)
    : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::runtime_error(path + ": cannot open the game log for writing");
  write("ULG5");
  write(protocol::format_server_param(params, sync_mode));
  write(protocol::format_player_param(protocol::PlayerParams{}));
  write(protocol::format_player_type(params));
}

GameLog::~GameLog() = default;

void GameLog::write(const std::string& line) {
  std::fwrite(line.data(), 1, line.size(), file_.get());
  std::fputc('\n', file_.get());
}

void GameLog::write_cycle(const Game& game, const std::vector<RefereeCall>& calls) {
  (void)calls;
  const int mode = static_cast<int>(game.play_mode());
  if (mode != last_mode_) {
    write("(playmode " + std::to_string(game.time()) + " " +
          std::string(protocol::play_mode_name(game.play_mode())) + ")");
    last_mode_ = mode;
  }
  const auto& score = game.referee().score();
  const std::string names =
      team_or_null(game.team_name('l')) + " " + team_or_null(game.team_name('r'));
  if (score != last_score_ || names != last_names_) {
    write("(team " + std::to_string(game.time()) + " " + names + " " + std::to_string(score[0]) +
          " " + std::to_string(score[1]) + ")");
    last_score_ = score;
    last_names_ = names;
  }
  write(format_show(game));
  std::fflush(file_.get());
}

std::string format_outcome(const Game& game, std::uint64_t seed, const std::string& log_path,
                           const OutcomeCounts& counts) {
  using json = nlohmann::ordered_json;
  const World& w = game.world();
  json j;
  j["scenario"] = game.scenario().name;
  j["seed"] = seed;
  j["outcome"] = game.outcome() ? game.outcome()->name : std::string("running");
  j["cycle"] = game.outcome() ? game.outcome()->cycle : game.time();
  if (!game.failure().empty()) j["failure"] = game.failure();
  j["score"] = {game.referee().score()[0], game.referee().score()[1]};
  j["ball"] = {w.ball().pos.x(), w.ball().pos.y()};
  j["ball_vel"] = {w.ball().vel.x(), w.ball().vel.y()};
  j["play_mode"] = std::string(protocol::play_mode_name(game.play_mode()));
  j["teams"] = {game.team_name('l'), game.team_name('r')};
  json players = json::array();
  for (std::size_t i = 0; i < w.player_count(); ++i) {
    const PlayerState& p = w.player(i);
    players.push_back({{"side", std::string(1, p.side)},
                       {"unum", p.unum},
                       {"external", game.is_external(i)},
                       {"connected", game.is_external(i) ? game.is_claimed(i) : true},
                       {"pos", {p.pos.x(), p.pos.y()}},
                       {"kicks", p.counts.kick}});
  }
  j["players"] = players;
  json kicks = json::array();
  for (const KickEvent& k : game.kick_history()) {
    kicks.push_back({{"cycle", k.cycle}, {"side", std::string(1, k.side)}, {"unum", k.unum}});
  }
  j["kicks"] = kicks;
  json calls = json::array();
  for (const RefereeCall& c : game.call_history()) {
    calls.push_back({{"cycle", c.time},
                     {"mode", std::string(protocol::play_mode_name(c.mode))},
                     {"message", c.message}});
  }
  j["referee"] = calls;
  j["protocol_errors"] = counts.protocol_errors;
  j["oversized_datagrams"] = counts.oversized_datagrams;
  j["stray_datagrams"] = counts.stray_datagrams;
  j["dropped_clients"] = counts.dropped_clients;
  j["reconnects"] = counts.reconnects;
  j["log"] = log_path;
  return j.dump(2) + "\n";
}

}  // namespace icp::sim
