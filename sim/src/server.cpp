#include "icp/sim/server.hpp"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "icp/protocol/command_limits.hpp"
#include "icp/protocol/command_parser.hpp"
#include "icp/protocol/ignored_command_reply.hpp"
#include "icp/protocol/overloaded.hpp"
#include "icp/protocol/param_messages.hpp"
#include "icp/protocol/server_message_printer.hpp"
#include "icp/sim/messages.hpp"
#include "icp/sim/player_actions.hpp"

namespace icp::sim {
namespace {

using Clock = std::chrono::steady_clock;

std::string error_text(std::string word) {
  return protocol::format_server_message(protocol::ErrorMessage{std::move(word)});
}

std::string referee_text(int time, std::string message) {
  return protocol::format_server_message(protocol::HearReferee{time, std::move(message), false});
}

/// The trainer's replies: `(ok move)` ... and `(ok ear on)` ...
std::string ok(protocol::OkReply::Command command) {
  return protocol::format_server_message(protocol::OkReply{command});
}

std::string switched(protocol::OkSwitchReply::Sense sense, bool on) {
  return protocol::format_server_message(protocol::OkSwitchReply{sense, on});
}

int ms_until(Clock::time_point t) {
  const auto d = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now()).count();
  return d < 0 ? 0 : static_cast<int>(d);
}

}  // namespace

std::vector<ModeChange> parse_mode_changes(const std::string& text) {
  std::vector<ModeChange> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t colon = part.find(':');
    std::optional<protocol::PlayMode> mode;
    int cycle = -1;
    if (colon != std::string::npos) {
      mode = protocol::parse_play_mode(part.substr(colon + 1));
      try {
        std::size_t used = 0;
        cycle = std::stoi(part.substr(0, colon), &used);
        if (used != colon) cycle = -1;
      } catch (const std::exception&) {
        cycle = -1;
      }
    }
    if (!mode || cycle < 0)
      throw std::invalid_argument("bad play-mode change '" + part +
                                  "' (expected CYCLE:MODE, e.g. 12:free_kick_r)");
    out.push_back({cycle, *mode});
    start = comma + 1;
  }
  return out;
}

Server::Server(const ServerOptions& options, const protocol::ServerParams& params,
               Scenario scenario)
    : options_(options),
      params_(params),
      game_(params, std::move(scenario), options.seed),
      player_socket_(options.host, options.player_port),
      trainer_socket_(options.host, options.trainer_port),
      see_rng_(options.seed * 2654435761u + 1u) {
  if (!options_.log_dir.empty()) {
    std::filesystem::create_directories(options_.log_dir);
    const std::string base = options_.log_name.empty()
                                 ? game_.scenario().name + "-" + std::to_string(options_.seed)
                                 : options_.log_name;
    const std::filesystem::path dir(options_.log_dir);
    log_ = std::make_unique<GameLog>((dir / (base + ".rcg")).string(), params_, options_.sync);
    outcome_path_ = (dir / (base + ".json")).string();
  }
}

Server::~Server() = default;

void Server::info(const std::string& line) const {
  if (!options_.quiet) std::cerr << "icp_server: " << line << "\n";
}

void Server::add_client(const protocol::Endpoint& peer, std::size_t player, double asked,
                        bool reconnect) {
  // The message forms spoken: the client's version, from v15 (what older
  // clients get too) up to rcssserver 19's.
  const double version = std::clamp(asked, 15.0, 19.0);
  // done = true: a client joining mid-cycle got no (think) for it yet, so the
  // cycle does not wait for it; it is waited for from the next cycle on.
  auto c = std::make_unique<Client>(
      Client{protocol::UdpSocket(options_.host, 0), peer, player, version, true});
  const PlayerState& p = game_.world().player(player);
  if (reconnect) {
    c->socket.send_to(peer, protocol::format_server_message(protocol::ReconnectReply{
                                p.side, std::string(protocol::play_mode_name(game_.play_mode()))}));
  } else {
    c->socket.send_to(
        peer, protocol::format_server_message(protocol::InitReply{
                  p.side, p.unum, std::string(protocol::play_mode_name(game_.play_mode()))}));
  }
  c->socket.send_to(peer, protocol::format_server_param(params_, options_.sync, version));
  c->socket.send_to(peer, protocol::format_player_param(protocol::PlayerParams{}));
  c->socket.send_to(peer, protocol::format_player_type(params_, version));
  info("player " + std::string(1, p.side) + " " + std::to_string(p.unum) + " (team " +
       game_.team_name(p.side) + ") connected from " + peer.to_string() + " on port " +
       std::to_string(c->socket.port()));
  clients_.push_back(std::move(c));
}

bool Server::refuse_oversized(const protocol::Datagram& d, const protocol::UdpSocket& via,
                              const protocol::Endpoint& to) {
  if (d.text.size() <= protocol::kMaxMessageSize) return false;
  // Not a protocol message: parsing part of it would run half a datagram.
  ++errors_;
  ++oversized_;
  info("refused a datagram of " + std::to_string(d.text.size()) + " bytes from " +
       d.from.to_string() + " (at most " + std::to_string(protocol::kMaxMessageSize) + ")");
  via.send_to(to, error_text("illegal_command_form"));
  return true;
}

void Server::refuse_stray(const protocol::Datagram& d, const protocol::UdpSocket& via,
                          const std::string& word, const std::string& why) {
  // Answered so that a misdirected client learns why; one short reply per
  // datagram, never more than came in.
  ++stray_;
  info("refused a datagram from " + d.from.to_string() + ": " + why);
  via.send_to(d.from, error_text(word));
}

bool Server::has_client_at(const protocol::Endpoint& peer) const {
  return std::any_of(clients_.begin(), clients_.end(),
                     [&](const std::unique_ptr<Client>& c) { return c->peer == peer; });
}

void Server::on_main_port(const protocol::Datagram& d) {
  const auto parsed = protocol::parse_player_message(d.text);
  if (parsed.commands.empty()) {
    ++errors_;
    player_socket_.send_to(d.from, error_text(parsed.ok() ? "illegal_command_form" : parsed.error));
    return;
  }
  const protocol::PlayerCommand& first = parsed.commands.front();
  const bool joins = std::holds_alternative<protocol::InitCmd>(first) ||
                     std::holds_alternative<protocol::ReconnectCmd>(first);
  if (joins && has_client_at(d.from)) {
    // One player per source: otherwise one socket could claim every slot.
    refuse_stray(d, player_socket_, "already_connected",
                 "that address and port already has a player");
    return;
  }
  if (const auto* init = std::get_if<protocol::InitCmd>(&first)) {
    const auto slot = game_.claim(init->team, init->goalie);
    if (!slot) {
      ++errors_;
      player_socket_.send_to(d.from, error_text("no_more_team_or_player_or_goalie"));
      return;
    }
    add_client(d.from, *slot, init->version, false);
    return;
  }
  if (const auto* rc = std::get_if<protocol::ReconnectCmd>(&first)) {
    auto slot = game_.reclaim(rc->team, rc->unum);
    if (!slot) {
      // rcssserver's reconnect of a restarted client: its old one let the
      // last cycle pass without (done) (or was dropped); the player stays
      // on the field. A client that is still answering keeps its player.
      if (Client* old = silent_client_of(rc->team, rc->unum)) {
        slot = old->player;
        old->player = static_cast<std::size_t>(-1);  // removed at the end of this poll
      }
    }
    if (!slot) {
      ++errors_;
      player_socket_.send_to(d.from, error_text("reconnect"));
      return;
    }
    ++reconnects_;
    add_client(d.from, *slot, 15.0, true);
    return;
  }
  ++errors_;
  player_socket_.send_to(d.from, error_text("illegal_command_form"));
}

void Server::on_client(Client& c, const std::string& text) {
  const auto parsed = protocol::parse_player_message(text);
  if (!parsed.ok()) {
    ++errors_;
    c.socket.send_to(c.peer, error_text(parsed.error));
  }
  for (const protocol::PlayerCommand& command : parsed.commands) {
    bool left = false;
    const auto refuse = [&] {
      ++errors_;
      c.socket.send_to(c.peer, error_text("illegal_command_form"));
    };
    if (const auto why = protocol::out_of_range(command, params_)) {
      info("refused from " + c.peer.to_string() + ": " + *why);
      refuse();
      continue;
    }
    const auto play = [&](const auto& cmd) { game_.submit(c.player, cmd); };
    std::visit(protocol::Overloaded{
                   [&](const protocol::DoneCmd&) { c.done = true; },
                   [&](const protocol::ByeCmd&) {
                     info("player index " + std::to_string(c.player) + " said bye");
                     game_.release(c.player);
                     c.player = static_cast<std::size_t>(-1);
                     left = true;
                   },
                   [&](const protocol::InitCmd&) { refuse(); },
                   [&](const protocol::ReconnectCmd&) { refuse(); },
                   [&](const protocol::SenseBodyCmd&) {
                     c.socket.send_to(
                         c.peer, format_sense_body(game_.time(), game_.world().player(c.player),
                                                   c.version));
                   },
                   [&](const protocol::ScoreCmd&) {
                     c.socket.send_to(c.peer,
                                      format_score(game_, game_.world().player(c.player).side));
                   },
                   [&](const protocol::IgnoredCmd& cmd) {
                     // rcssserver answers some of these ((ok synch_see), ...).
                     const std::string reply = protocol::rcssserver_reply(cmd);
                     if (!reply.empty()) c.socket.send_to(c.peer, reply);
                   },
                   [&](const protocol::DashCmd& cmd) { play(cmd); },
                   [&](const protocol::TurnCmd& cmd) { play(cmd); },
                   [&](const protocol::KickCmd& cmd) { play(cmd); },
                   [&](const protocol::MoveCmd& cmd) { play(cmd); },
                   [&](const protocol::CatchCmd& cmd) { play(cmd); },
                   [&](const protocol::TackleCmd& cmd) { play(cmd); },
                   [&](const protocol::TurnNeckCmd& cmd) { play(cmd); },
                   [&](const protocol::ChangeViewCmd& cmd) { play(cmd); },
                   [&](const protocol::ChangeFocusCmd& cmd) { play(cmd); },
                   [&](const protocol::SayCmd& cmd) { play(cmd); },
               },
               command);
    if (left) return;
  }
}

void Server::on_trainer(const protocol::Datagram& d) {
  // One trainer at a time: the first source keeps the port until its (bye),
  // so a stray (look) cannot replace a trainer the sync mode waits for.
  if (trainer_ && !(trainer_->peer == d.from)) {
    refuse_stray(d, trainer_socket_, "trainer_busy",
                 "the trainer port is taken by " + trainer_->peer.to_string());
    return;
  }
  if (!trainer_) trainer_ = Trainer{d.from};
  Trainer& t = *trainer_;
  const auto parsed = protocol::parse_trainer_message(d.text);
  if (!parsed.ok()) {
    ++errors_;
    trainer_socket_.send_to(t.peer, error_text(parsed.error));
  }
  for (const protocol::TrainerCommand& command : parsed.commands) {
    bool left = false;
    if (const auto why = protocol::out_of_range(command, params_)) {
      info("refused from trainer " + t.peer.to_string() + ": " + *why);
      ++errors_;
      trainer_socket_.send_to(t.peer, error_text("illegal_command_form"));
      continue;
    }
    const std::string reply = std::visit(
        protocol::Overloaded{
            [&](const protocol::TrainerInitCmd&) -> std::string {
              if (!t.sync) t.done = true;  // waited for from the next cycle on
              t.sync = true;
              return protocol::format_server_message(protocol::TrainerInitReply{});
            },
            [&](const protocol::TrainerMoveBallCmd& mb) -> std::string {
              game_.trainer_move_ball({mb.x, mb.y}, {mb.vx.value_or(0.0), mb.vy.value_or(0.0)});
              return ok(protocol::OkReply::Command::Move);
            },
            [&](const protocol::TrainerMovePlayerCmd& mp) -> std::string {
              char side = 0;
              if (game_.team_name('l') == mp.team) {
                side = 'l';
              } else if (game_.team_name('r') == mp.team) {
                side = 'r';
              }
              std::optional<Eigen::Vector2d> vel;
              if (mp.vx && mp.vy) vel = Eigen::Vector2d(*mp.vx, *mp.vy);
              if (side != 0 &&
                  game_.trainer_move_player(side, mp.unum, {mp.x, mp.y}, mp.body, vel)) {
                return ok(protocol::OkReply::Command::Move);
              }
              ++errors_;
              return error_text("illegal_object_form");
            },
            [&](const protocol::TrainerChangeModeCmd& cm) -> std::string {
              game_.trainer_change_mode(cm.mode);
              return ok(protocol::OkReply::Command::ChangeMode);
            },
            [&](const protocol::TrainerStartCmd&) -> std::string {
              game_.trainer_start();
              return ok(protocol::OkReply::Command::Start);
            },
            [&](const protocol::TrainerLookCmd&) -> std::string { return format_look(game_); },
            [&](const protocol::TrainerRecoverCmd&) -> std::string {
              game_.trainer_recover();
              return ok(protocol::OkReply::Command::Recover);
            },
            [&](const protocol::TrainerDoneCmd&) -> std::string {
              t.done = true;
              return {};
            },
            [&](const protocol::TrainerByeCmd&) -> std::string {
              left = true;
              return {};
            },
            [&](const protocol::TrainerEarCmd& ear) -> std::string {
              t.ear = ear.on;
              return switched(protocol::OkSwitchReply::Sense::Ear, ear.on);
            },
            [&](const protocol::TrainerEyeCmd& eye) -> std::string {
              t.eye = eye.on;
              return switched(protocol::OkSwitchReply::Sense::Eye, eye.on);
            },
        },
        command);
    if (left) {
      trainer_.reset();
      return;
    }
    if (!reply.empty()) trainer_socket_.send_to(t.peer, reply);
  }
}

void Server::poll_once(int timeout_ms) {
  std::vector<pollfd> fds;
  fds.push_back({player_socket_.fd(), POLLIN, 0});
  fds.push_back({trainer_socket_.fd(), POLLIN, 0});
  for (const auto& c : clients_) fds.push_back({c->socket.fd(), POLLIN, 0});
  const int n = ::poll(fds.data(), fds.size(), timeout_ms);
  if (n <= 0) return;
  if (fds[0].revents & POLLIN) {
    while (auto d = player_socket_.receive()) {
      if (!refuse_oversized(*d, player_socket_, d->from)) on_main_port(*d);
    }
  }
  if (fds[1].revents & POLLIN) {
    while (auto d = trainer_socket_.receive()) {
      if (!refuse_oversized(*d, trainer_socket_, d->from)) on_trainer(*d);
    }
  }
  const std::size_t known = fds.size() - 2;
  for (std::size_t k = 0; k < known && k < clients_.size(); ++k) {
    if (!(fds[k + 2].revents & POLLIN)) continue;
    Client& c = *clients_[k];
    while (auto d = c.socket.receive()) {
      if (c.player == static_cast<std::size_t>(-1)) break;
      // The port is its client's alone: a datagram from elsewhere would
      // steer the player and take over its stream.
      if (!(d->from == c.peer)) {
        refuse_stray(
            *d, c.socket, "not_your_port",
            "port " + std::to_string(c.socket.port()) + " belongs to " + c.peer.to_string());
        continue;
      }
      if (c.lapsed) {
        c.lapsed = false;
        c.missed = 0;
        info("player index " + std::to_string(c.player) + " is back: waited for again");
      }
      if (!refuse_oversized(*d, c.socket, c.peer)) on_client(c, d->text);
    }
  }
  std::erase_if(clients_, [](const std::unique_ptr<Client>& c) {
    return c->player == static_cast<std::size_t>(-1);
  });
}

bool Server::all_done() const {
  for (const auto& c : clients_) {
    if (!c->done && !c->lapsed) return false;
  }
  return !(trainer_ && trainer_->sync && !trainer_->done);
}

void Server::note_missed_cycle() {
  for (const auto& c : clients_) {
    if (c->done || c->lapsed) {
      if (c->done) c->missed = 0;
      continue;
    }
    if (++c->missed < kMissedCyclesToDrop) continue;
    c->lapsed = true;
    ++dropped_;
    const PlayerState& p = game_.world().player(c->player);
    // Said even with --quiet: a run that went on without a player is not a normal run.
    std::cerr << "icp_server: player " << p.side << " " << p.unum << " (" << c->peer.to_string()
              << ") missed " << c->missed << " cycles in a row: no longer waited for (cycle "
              << game_.time() << ")" << std::endl;
  }
  if (trainer_ && trainer_->sync) {
    if (trainer_->done) {
      trainer_->missed = 0;
    } else if (++trainer_->missed >= kMissedCyclesToDrop) {
      ++dropped_;
      std::cerr << "icp_server: the trainer (" << trainer_->peer.to_string() << ") missed "
                << trainer_->missed << " cycles in a row: forgotten (cycle " << game_.time() << ")"
                << std::endl;
      trainer_.reset();  // the port is free for another trainer
    }
  }
}

Server::Client* Server::silent_client_of(const std::string& team, int unum) {
  for (const auto& c : clients_) {
    // Missed the last cycle: a client that answers keeps its player.
    if (c->missed == 0 || c->player == static_cast<std::size_t>(-1)) continue;
    const PlayerState& p = game_.world().player(c->player);
    if (p.unum == unum && game_.team_name(p.side) == team) return c.get();
  }
  return nullptr;
}

void Server::send_cycle_messages() {
  const std::vector<RefereeCall> calls = game_.take_calls();
  const int t = game_.time();
  const World& w = game_.world();
  for (const auto& c : clients_) {
    const PlayerState& me = w.player(c->player);
    for (const RefereeCall& call : calls) c->socket.send_to(c->peer, referee_text(t, call.message));
    for (const Said& s : game_.said()) {
      if (s.speaker == c->player) continue;
      const PlayerState& sp = w.player(s.speaker);
      const Eigen::Vector2d rel = sp.pos - me.pos;
      if (rel.norm() > params_.audio_cut_dist) continue;
      const double dir =
          normalize_angle(protocol::rad2deg(std::atan2(rel.y(), rel.x())) - (me.body + me.neck));
      c->socket.send_to(c->peer,
                        format_hear_player(t, dir, sp.side == me.side, sp.unum, s.message));
    }
    c->socket.send_to(c->peer, format_sense_body(t, me, c->version));
    // Wide view: every second cycle, as its visual interval is twice as long.
    if (options_.see && (me.view_width != 2 || t % 2 == 0)) {
      c->socket.send_to(c->peer, format_see(game_, c->player, VisualParams{}, see_rng_));
    }
    c->socket.send_to(c->peer, format_fullstate(game_, c->player, c->version));
    if (options_.sync && !game_.outcome())
      c->socket.send_to(c->peer, protocol::format_server_message(protocol::Think{}));
    c->done = false;
  }
  if (trainer_) {
    if (trainer_->ear) {
      for (const RefereeCall& call : calls) {
        trainer_socket_.send_to(trainer_->peer, protocol::format_server_message(protocol::HearReferee{
                                                    t, call.message, true}));
      }
    }
    if (trainer_->eye) trainer_socket_.send_to(trainer_->peer, format_see_global(game_));
    if (options_.sync && trainer_->sync && !game_.outcome())
      trainer_socket_.send_to(trainer_->peer, protocol::format_server_message(protocol::Think{}));
    trainer_->done = false;
  }
  if (log_) log_->write_cycle(game_, calls);
}

void Server::step_cycle() {
  for (const ModeChange& m : options_.mode_changes) {
    if (m.cycle != game_.time()) continue;
    info("change_mode " + std::string(protocol::play_mode_name(m.mode)) + " after cycle " +
         std::to_string(m.cycle));
    game_.trainer_change_mode(m.mode);
  }
  game_.step();
  ++cycles_;
  if (options_.max_cycles > 0 && game_.time() >= options_.max_cycles) game_.end("cycle_limit");
}

void Server::finish(const std::string& reason) {
  if (finished_) return;
  finished_ = true;
  game_.end(reason);
  // Clients learn that the run is over as they would at the end of a match.
  for (const auto& c : clients_) {
    c->socket.send_to(c->peer, referee_text(game_.time(), "time_over"));
  }
  if (!outcome_path_.empty()) {
    std::ofstream out(outcome_path_, std::ios::binary);
    out << format_outcome(game_, options_.seed, log_ ? log_->path() : std::string(),
                          OutcomeCounts{errors_, oversized_, stray_, dropped_, reconnects_});
  }
  if (!options_.quiet) {
    std::cout << "icp_server outcome=" << game_.outcome()->name
              << " cycle=" << game_.outcome()->cycle << " score=" << game_.referee().score()[0]
              << ":" << game_.referee().score()[1] << std::endl;
  }
}

int Server::run(const std::atomic<bool>& stop) {
  const int want = options_.wait_clients >= 0 ? options_.wait_clients
                                              : static_cast<int>(game_.external_slot_count());
  const auto connect_deadline =
      Clock::now() + std::chrono::milliseconds(options_.connect_timeout_ms);
  while (static_cast<int>(game_.claimed_slot_count()) < want) {
    if (stop) {
      finish("interrupted");
      return 130;
    }
    if (Clock::now() >= connect_deadline) {
      info("only " + std::to_string(game_.claimed_slot_count()) + " of " + std::to_string(want) +
           " clients connected");
      finish("missing_clients");
      return 2;
    }
    poll_once(20);
  }
  send_cycle_messages();
  auto tick = Clock::now();
  while (!game_.outcome()) {
    if (options_.sync) {
      const auto deadline = Clock::now() + std::chrono::milliseconds(params_.synch_timeout_ms);
      poll_once(0);
      while (!all_done() && Clock::now() < deadline && !stop) {
        poll_once(std::min(20, ms_until(deadline)));
      }
      note_missed_cycle();
    } else {
      tick += std::chrono::milliseconds(params_.simulator_step_ms);
      while (Clock::now() < tick && !stop) poll_once(std::min(20, ms_until(tick)));
    }
    if (stop) {
      finish("interrupted");
      return 130;
    }
    step_cycle();
    send_cycle_messages();
  }
  finish(game_.outcome()->name);
  if (!game_.failure().empty()) {
    // An error, not a result: said even with --quiet, and a distinct exit code.
    std::cerr << "icp_server: error: the world is no longer finite after cycle " << game_.time()
              << ": " << game_.failure() << " (outcome non_finite)" << std::endl;
    return 3;
  }
  return 0;
}

}  // namespace icp::sim
