#include "icp/sim/game_log.hpp"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "icp/sim/command_parser.hpp"
#include "icp/sim/param_table.hpp"

namespace icp::sim {
namespace {

std::string q(double v, double step) { return format_number(std::round(v / step) * step + 0.0); }

std::string team_or_null(const std::string& name) { return name.empty() ? "null" : name; }

std::string hex_state(unsigned flags) {
  if (flags == 0) return "0";
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", flags);
  return buf;
}

}  // namespace

std::string format_show(const Game& game) {
  const World& w = game.world();
  const auto& score = game.referee().score();
  std::string s = "(show " + std::to_string(game.time());
  s += " (pm " + std::to_string(static_cast<int>(game.play_mode())) + ")";
  s += " (tm " + team_or_null(game.team_name('l')) + " " + team_or_null(game.team_name('r')) +
       " " + std::to_string(score[0]) + " " + std::to_string(score[1]) + ")";
  const BallState& b = w.ball();
  s += " ((b) " + q(b.pos.x(), 1e-4) + " " + q(b.pos.y(), 1e-4) + " " + q(b.vel.x(), 1e-4) + " " +
       q(b.vel.y(), 1e-4) + ")";
  for (const PlayerState& p : w.players()) {
    const CommandCounts& c = p.counts;
    s += " ((";
    s += p.side;
    s += ' ';
    s += std::to_string(p.unum);
    s += ") 0 ";
    s += hex_state(p.enabled ? p.flags : 0u);
    for (const std::string& v : {q(p.pos.x(), 1e-4), q(p.pos.y(), 1e-4), q(p.vel.x(), 1e-4),
                                 q(p.vel.y(), 1e-4), q(p.body, 1e-3), q(p.neck, 1e-3)}) {
      s += ' ';
      s += v;
    }
    s += p.high_quality ? " (v h " : " (v l ";
    s += p.view_width == 0 ? "60)" : p.view_width == 2 ? "180)" : "90)";
    s += " (s";
    for (const std::string& v :
         {q(p.stamina, 1e-3), q(p.effort, 1e-4), q(p.recovery, 1e-4), q(p.capacity, 1e-3)}) {
      s += ' ';
      s += v;
    }
    s += ')';
    s += " (c " + std::to_string(c.kick) + " " + std::to_string(c.dash) + " " +
         std::to_string(c.turn) + " " + std::to_string(c.catch_) + " " + std::to_string(c.move) +
         " " + std::to_string(c.turn_neck) + " " + std::to_string(c.change_view) + " " +
         std::to_string(c.say) + " 0 0 0))";
  }
  return s + ")";
}

GameLog::GameLog(const std::string& path, const ServerParams& params, bool sync_mode)
    : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::runtime_error(path + ": cannot open the game log for writing");
  write("ULG5");
  write(format_server_param(params, sync_mode));
  write(format_player_param(PlayerParams{}));
  write(format_player_type(params));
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
          std::string(play_mode_name(game.play_mode())) + ")");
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
                           long errors) {
  using json = nlohmann::ordered_json;
  const World& w = game.world();
  json j;
  j["scenario"] = game.scenario().name;
  j["seed"] = seed;
  j["outcome"] = game.outcome() ? game.outcome()->name : std::string("running");
  j["cycle"] = game.outcome() ? game.outcome()->cycle : game.time();
  j["score"] = {game.referee().score()[0], game.referee().score()[1]};
  j["ball"] = {w.ball().pos.x(), w.ball().pos.y()};
  j["ball_vel"] = {w.ball().vel.x(), w.ball().vel.y()};
  j["play_mode"] = std::string(play_mode_name(game.play_mode()));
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
  j["protocol_errors"] = errors;
  j["log"] = log_path;
  return j.dump(2) + "\n";
}

}  // namespace icp::sim
