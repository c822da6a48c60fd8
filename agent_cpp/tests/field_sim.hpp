#pragma once

// A test-only integrator of the rcssserver motion model (no noise, no
// collisions) that produces full-state messages, so abilities can be run
// for many cycles without a server.
#include <cmath>

#include "icp/agent/body_command.hpp"
#include "icp/agent/motion.hpp"
#include "icp/agent/world_model.hpp"
#include "icp/protocol/full_state.hpp"

namespace icp::agent::testing {

struct FieldSim {
  protocol::ServerParams sp;
  protocol::FullState fs;
  std::size_t self = 0;  ///< index of the controlled player in fs.players

  FieldSim() { fs.play_mode = "play_on"; }

  protocol::FullStatePlayer& add_player(char side, int unum, Vec2 pos, double body = 0) {
    protocol::FullStatePlayer p;
    p.side = side;
    p.unum = unum;
    p.pos = pos;
    p.body = body;
    fs.players.push_back(p);
    return fs.players.back();
  }

  /// One server cycle with `c` executed by the controlled player.
  void step(const BodyCommand& c) {
    auto& me = fs.players[self];
    for (auto& p : fs.players) p.kicked = false;
    if (const auto* kick = std::get_if<protocol::KickCmd>(&c)) {
      BodySim s{me.pos, me.vel, me.body, me.effort};
      if ((fs.ball_pos - me.pos).norm() <= sp.kickable_distance()) {
        const double power = std::clamp(kick->power, 0.0, sp.max_power);
        Vec2 accel = polar(power * kick_rate(s, fs.ball_pos, sp), me.body + kick->dir);
        if (accel.norm() > sp.ball_accel_max) accel *= sp.ball_accel_max / accel.norm();
        fs.ball_vel += accel;
        me.kicked = true;
      }
    }
    if (const auto* move = std::get_if<protocol::MoveCmd>(&c)) me.pos = {move->x, move->y};
    for (std::size_t i = 0; i < fs.players.size(); ++i) {
      auto& p = fs.players[i];
      BodySim s{p.pos, p.vel, p.body, p.effort};
      simulate(s,
               i == self && (std::holds_alternative<protocol::DashCmd>(c) ||
                             std::holds_alternative<protocol::TurnCmd>(c))
                   ? c
                   : BodyCommand{},
               sp);
      p.pos = s.pos;
      p.vel = s.vel;
      p.body = s.body;
    }
    if (fs.ball_vel.norm() > sp.ball_speed_max)
      fs.ball_vel *= sp.ball_speed_max / fs.ball_vel.norm();
    fs.ball_pos += fs.ball_vel;
    fs.ball_vel *= sp.ball_decay;
    ++fs.time;
  }
};

}  // namespace icp::agent::testing
