#include "icp/agent/basic_agent.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "icp/agent/ability_factory.hpp"
#include "icp/agent/ability_table.hpp"
#include "icp/agent/blackboard/error.hpp"
#include "icp/protocol/command_printer.hpp"
#include "icp/protocol/overloaded.hpp"
#include "icp/protocol/param_table.hpp"
#include "icp/protocol/server_message_parser.hpp"

namespace icp::agent {

std::string BasicAgent::default_blackboard_name(const std::string& team, int unum) {
  return "/icp_bb_" + team + "_" + std::to_string(unum);
}

BasicAgent::BasicAgent(AgentConfig config, Logger& log)
    : config_(std::move(config)),
      log_(log),
      bb_(config_.blackboard.empty() ? default_blackboard_name(config_.team, config_.unum)
                                     : config_.blackboard,
          ability_decls()),
      socket_(config_.host, static_cast<std::uint16_t>(config_.port)),
      sync_(config_.sync) {
  wm_.set_ball_filter(config_.ball_filter);
  if (!config_.formation.empty()) {
    formation_ = std::make_shared<const Formation>(Formation::load(config_.formation));
    formation_play_ = std::make_unique<FormationPlay>(formation_);
    log_.log(Logger::kInfo, "formation {} ({})", formation_->name(), config_.formation);
  }
  log_.log(Logger::kInfo, "blackboard {} (generation {})", bb_.name(), bb_.generation());
}

void BasicAgent::connect() {
  const std::atomic<bool> never{false};
  connect(never);
}

bool BasicAgent::connect(const std::atomic<bool>& stop) {
  // Every wait here checks `stop`: a body told to stop while it waits for
  // its controller or the server must not outlive its run by seconds.
  if (config_.await_controller_s > 0) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(config_.await_controller_s);
    while (bb_.controller().state != bb::PeerState::kAttached &&
           std::chrono::steady_clock::now() < deadline && !stop.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (stop.load()) return false;
    log_.log(Logger::kInfo, "controller {}", bb::to_string(bb_.controller().state));
  }
  const std::string hello =
      config_.reconnect
          ? protocol::format_command(protocol::ReconnectCmd{config_.team, config_.unum})
          : protocol::format_command(protocol::InitCmd{
                config_.team, static_cast<double>(config_.version), config_.goalie});
  // A reconnect is refused while the old client of the slot still answers
  // (until it has let a synchronous cycle pass without (done)): the server
  // is alive and answering, so ask again for a while.
  const auto reconnect_until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int refusals = 0;
  for (int attempt = 0; attempt < 10; ++attempt) {
    if (stop.load()) return false;
    socket_.send(hello);
    bool ask_again = false;
    for (int waited = 0; waited < 1000 && !ask_again && !stop.load(); waited += 100) {
      auto text = socket_.receive(100, true);
      if (!text) continue;
      std::string error;
      auto m = protocol::parse_server_message(*text, &error);
      if (!m) continue;
      if (const auto* init = std::get_if<protocol::InitReply>(&*m)) {
        wm_.set_identity(init->side, init->unum);
        if (init->unum != config_.unum)
          log_.log(Logger::kWarn, "server assigned uniform number {} (asked for {})", init->unum,
                   config_.unum);
        log_.log(Logger::kInfo, "connected as {} {} ({})", init->side, init->unum, init->play_mode);
        return true;
      }
      if (const auto* re = std::get_if<protocol::ReconnectReply>(&*m)) {
        wm_.set_identity(re->side, config_.unum);
        log_.log(Logger::kInfo, "reconnected as {} {}", re->side, config_.unum);
        return true;
      }
      if (const auto* err = std::get_if<protocol::ErrorMessage>(&*m)) {
        if (config_.reconnect && err->word == "reconnect" &&
            std::chrono::steady_clock::now() < reconnect_until) {
          if (refusals++ % 10 == 0)
            log_.log(Logger::kInfo, "server still holds player {} for its old client; asking again",
                     config_.unum);
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          attempt = 0;
          ask_again = true;
          continue;
        }
        throw std::runtime_error("server refused " + hello + ": " + err->word);
      }
    }
  }
  if (stop.load()) return false;
  throw std::runtime_error("no answer from the soccer server at " + config_.host + ":" +
                           std::to_string(config_.port));
}

void BasicAgent::push(std::uint32_t kind, std::uint64_t id, const char* text,
                      const std::string& reason, int player) {
  bb::Event e;
  e.kind = kind;
  e.id = id;
  e.cycle = wm_.cycle();
  e.player = player;
  if (text) std::snprintf(e.text, sizeof e.text, "%s", text);
  std::snprintf(e.reason, sizeof e.reason, "%s", reason.c_str());
  outbox_.push_back(e);
}

void BasicAgent::flush_events() {
  if (outbox_.empty()) return;
  const std::size_t queued = bb_.push_events(outbox_);
  if (queued == outbox_.size()) dropped_ = 0;
  for (std::size_t i = queued; i < outbox_.size(); ++i) {
    if (dropped_++ % 100 == 0)
      log_.log(Logger::kWarn, "event queue full: {} event(s) dropped (the controller is told)",
               dropped_);
  }
  outbox_.clear();
}

void BasicAgent::on_fullstate(const protocol::FullState& fs) {
  const auto events = wm_.update(fs);
  acted_ = false;
  bb_.publish(wm_.snapshot());
  // Events are for an attached controller; a new one starts from the world.
  if (bb_.controller().state != bb::PeerState::kAttached) {
    if (hook_) hook_(wm_);
    return;
  }
  for (const auto& e : events) {
    switch (e.kind) {
      case WorldEvent::kPlaymode:
        log_.log(Logger::kDebug, "cycle {}: play mode {}", wm_.cycle(), e.playmode);
        push(bb::Event::kPlaymode, 0, e.playmode.c_str());
        break;
      case WorldEvent::kBallKicked:
        push(bb::Event::kBallKicked, 0, nullptr, {}, e.player);
        break;
      case WorldEvent::kPassReceived:
        push(bb::Event::kPassReceived, 0, nullptr, {}, e.player);
        break;
    }
  }
  push(bb::Event::kCycle, 0, nullptr);
  if (hook_) hook_(wm_);
}

void BasicAgent::end_current(bool ok, const std::string& reason) {
  if (!current_) return;
  log_.log(Logger::kDebug, "cycle {}: {} {} {}", wm_.cycle(), current_->name(),
           ok ? "done" : "failed", reason);
  push(ok ? bb::Event::kDone : bb::Event::kFailed, current_id_, current_->name(), reason);
  current_.reset();
}

void BasicAgent::act() {
  if (acted_) return;  // one command per full state
  acted_ = true;
  const bb::PeerStatus ctl = bb_.controller();
  if (ctl.state != controller_state_) {
    log_.log(ctl.state == bb::PeerState::kDied ? Logger::kWarn : Logger::kInfo,
             "controller {} (pid {})", bb::to_string(ctl.state), ctl.pid);
    controller_state_ = ctl.state;
  }
  if (current_ &&
      (ctl.state != bb::PeerState::kAttached || ctl.generation != current_generation_)) {
    log_.log(Logger::kInfo, "cycle {}: stopping {}: its controller is gone", wm_.cycle(),
             current_->name());
    current_.reset();  // nobody to tell: a new controller discards old events
  }
  while (auto c = next_command(ctl)) {
    if (current_) end_current(false, "preempted");
    std::string reason;
    auto ability = make_ability(*c, reason, AbilityContext{formation_});
    const std::string name(c->ability, strnlen(c->ability, sizeof c->ability));
    if (!ability) {
      log_.log(Logger::kWarn, "command {} {}: {}", c->id, name, reason);
      push(bb::Event::kFailed, c->id, name.c_str(), reason);
      continue;
    }
    current_ = std::move(ability);
    current_id_ = c->id;
    current_generation_ = c->controller_generation;
    log_.log(Logger::kDebug, "cycle {}: start {} (id {})", wm_.cycle(), name, c->id);
    push(bb::Event::kStarted, c->id, name.c_str());
  }
  if (!current_) {
    // A body of its own: it plays the formation until a controller comes.
    if (formation_play_ && ctl.state != bb::PeerState::kAttached) {
      const std::string text = to_protocol(formation_play_->step(wm_));
      if (!text.empty()) socket_.send(text);
    }
    return;
  }
  const AbilityStep step = current_->step(wm_);
  const std::string text = to_protocol(step.command);
  if (!text.empty()) socket_.send(text);
  if (step.status == AbilityStep::kDone) end_current(true, {});
  if (step.status == AbilityStep::kFailed) end_current(false, step.reason);
}

std::optional<bb::Command> BasicAgent::next_command(const bb::PeerStatus& controller) {
  if (!lockstep()) return bb_.pop_command();
  while (!next_commands_.empty()) {
    const bb::Command c = next_commands_.front();
    next_commands_.pop_front();
    if (c.controller_generation == controller.generation) return c;
  }
  return std::nullopt;
}

void BasicAgent::await_controller() {
  if (config_.wait_controller_ms <= 0) return;
  ++lockstep_cycles_;
  if (bb_.controller().state == bb::PeerState::kAttached &&
      !bb_.wait_controller_ready(std::int64_t{config_.wait_controller_ms} * 1'000'000) &&
      bb_.controller().state == bb::PeerState::kAttached) {
    ++lockstep_late_;
    log_.log(Logger::kInfo, "cycle {}: no report from the controller within {} ms, going on",
             wm_.cycle(), config_.wait_controller_ms);
  }
  // Everything queued up to the report was decided on this cycle or before.
  while (auto c = bb_.pop_command()) next_commands_.push_back(*c);
}

void BasicAgent::log_lockstep() const {
  if (lockstep_cycles_ == 0) return;
  log_.log(Logger::kInfo, "lockstep: {} cycles, {} of them without the controller's report",
           lockstep_cycles_, lockstep_late_);
}

int BasicAgent::run(const std::atomic<bool>& stop) {
  try {
    return serve(stop);
  } catch (const bb::BlackboardError& e) {
    if (current_) {
      log_.log(Logger::kError, "cycle {}: stopping {}: the blackboard cannot be trusted",
               wm_.cycle(), current_->name());
    }
    current_.reset();
    next_commands_.clear();
    socket_.send(protocol::format_command(protocol::ByeCmd{}));
    log_lockstep();
    throw;
  }
}

void BasicAgent::refuse_without_fullstate(const protocol::SExp& server_param) {
  // The world model is built from (fullstate ...) only (no localisation from
  // see): on a server that sends this side none it would never update, so
  // the body stops before the game and says which parameter to set.
  const std::string name = std::string("fullstate_") + wm_.side();
  for (const protocol::SExp& item : server_param.items) {
    if (item.head() != name) continue;
    const std::optional<double> value = item.at(1) ? item.at(1)->number() : std::nullopt;
    if (!value || *value != 0.0) return;
    socket_.send(protocol::format_command(protocol::ByeCmd{}));
    throw std::runtime_error("the server sends no full state to side " +
                             std::string(1, wm_.side()) + " (server::" + name +
                             " is 0); this agent's world model needs it: start rcssserver with "
                             "server::" + name + "=true");
  }
}

int BasicAgent::serve(const std::atomic<bool>& stop) {
  using clock = std::chrono::steady_clock;
  auto last_heard = clock::now();
  while (!stop.load()) {
    auto text = socket_.receive(10);
    if (!text) {
      // Keep watching the controller even when the server is quiet.
      const auto ctl = bb_.controller();
      if (current_ && ctl.state != bb::PeerState::kAttached) {
        log_.log(Logger::kInfo, "stopping {}: its controller is gone", current_->name());
        current_.reset();
      }
      const double silent = std::chrono::duration<double>(clock::now() - last_heard).count();
      if (silent > 0.1) flush_events();  // a full state that no (think) followed
      if (silent > config_.server_timeout_s) {
        log_.log(Logger::kWarn, "the server was silent for {:.1f} s", silent);
        log_lockstep();
        return time_over_ || wm_.playmode() == "time_over" ? 0 : 3;
      }
      continue;
    }
    last_heard = clock::now();
    std::string error;
    auto m = protocol::parse_server_message(*text, &error);
    if (!m) {
      log_.log(Logger::kWarn, "unparsable message ({}): {:.80}", error, *text);
      continue;
    }
    // In sync mode a cycle's events go out with those of its (think), in one
    // batch: the controller never sees part of a cycle.
    bool hold = false;
    std::visit(protocol::Overloaded{
                   [&](const protocol::FullState& fs) {
                     flush_events();
                     on_fullstate(fs);
                     if (!sync_) act();
                     hold = sync_;
                   },
                   [&](const protocol::Think&) {
                     if (!sync_) log_.log(Logger::kInfo, "server is in synchronous mode");
                     sync_ = true;
                     const bool new_cycle = !acted_;
                     act();
                     flush_events();
                     if (new_cycle) await_controller();
                     socket_.send(protocol::format_command(protocol::DoneCmd{}));
                   },
                   [&](const protocol::ServerParamMessage& sp) {
                     refuse_without_fullstate(sp.form);
                     protocol::ServerParams p = wm_.params();
                     const int used = protocol::apply_server_param(p, sp.form);
                     wm_.set_params(p);
                     log_.log(Logger::kDebug, "server_param: {} parameters taken", used);
                   },
                   [&](const protocol::ErrorMessage& err) {
                     log_.log(Logger::kWarn, "server error: {}", err.word);
                   },
                   [&](const protocol::HearReferee& hear) {
                     // The body stays (its controller may still be finishing) until the
                     // server falls silent or it is stopped.
                     if (hear.message == "time_over" && !time_over_) {
                       log_.log(Logger::kInfo, "cycle {}: time over", hear.time);
                       time_over_ = true;
                       // The controller learns that the game is over, not only,
                       // later, that its body is gone.
                       if (bb_.controller().state == bb::PeerState::kAttached) {
                         push(bb::Event::kPlaymode, 0, "time_over");
                         flush_events();
                       }
                     }
                   },
                   // Answers to the connection's init, and what the body does not use.
                   [](const protocol::InitReply&) {},
                   [](const protocol::ReconnectReply&) {},
                   [](const protocol::SenseBody&) {},
                   [](const protocol::HearPlayer&) {},
                   [](const protocol::ScoreMessage&) {},
                   [](const protocol::SeeMessage&) {},  // the body reads (fullstate)
                   // The trainer's replies: never sent to a player.
                   [](const protocol::OkReply&) {},
                   [](const protocol::OkSwitchReply&) {},
                   [](const protocol::TrainerInitReply&) {},
                   [](const protocol::LookReply&) {},
                   [](const protocol::OtherMessage&) {},
               },
               *m);
    if (!hold) flush_events();
  }
  socket_.send(protocol::format_command(protocol::ByeCmd{}));
  log_lockstep();
  return 0;
}

}  // namespace icp::agent
