#include "icp/sim/messages.hpp"

#include <cmath>

#include "icp/protocol/server_message_printer.hpp"
#include "icp/sim/player_actions.hpp"

namespace icp::sim {
namespace {

const char* view_width_name(int w) { return w == 0 ? "narrow" : w == 2 ? "wide" : "normal"; }

}  // namespace

std::string format_hear_player(int time, double dir, bool teammate, int unum,
                               const std::string& message) {
  return protocol::format_server_message(protocol::HearPlayer{
      time, static_cast<int>(std::lround(dir)), teammate, teammate ? unum : 0, message});
}

std::string play_mode_string(const Game& game) {
  const protocol::PlayMode m = game.play_mode();
  if (game.referee().ball_catcher()) {
    if (m == protocol::PlayMode::FreeKickL)
      return std::string(protocol::goalie_catch_ball_name('l'));
    if (m == protocol::PlayMode::FreeKickR)
      return std::string(protocol::goalie_catch_ball_name('r'));
  }
  return std::string(protocol::play_mode_name(m));
}

std::string format_sense_body(int time, const PlayerState& p, double version) {
  const double speed = p.vel.norm();
  const double head = p.body + p.neck;
  const double speed_dir =
      speed > 0.0 ? normalize_angle(protocol::rad2deg(std::atan2(p.vel.y(), p.vel.x())) - head)
                  : 0.0;
  const CommandCounts& c = p.counts;
  protocol::SenseBody sb;
  sb.time = time;
  sb.view_quality = p.high_quality ? "high" : "low";
  sb.view_width = view_width_name(p.view_width);
  sb.stamina = std::floor(p.stamina + 0.5);
  sb.effort = p.effort;
  sb.capacity = std::floor(p.capacity + 0.5);
  sb.speed = std::round(speed * 100.0) / 100.0;
  sb.speed_dir = static_cast<int>(std::lround(speed_dir));
  sb.head_angle = static_cast<int>(std::lround(p.neck));
  sb.kick = c.kick;
  sb.dash = c.dash;
  sb.turn = c.turn;
  sb.say = c.say;
  sb.turn_neck = c.turn_neck;
  sb.catch_count = c.catch_;
  sb.move = c.move;
  sb.change_view = c.change_view;
  sb.tackle_expires = p.tackle_cycles;
  sb.tackle_count = c.tackle;
  if (version >= 18.0) {
    sb.change_focus = c.change_focus;
    sb.focus_point = protocol::FocusPoint{p.focus_dist, p.focus_dir};
  }
  return protocol::format_server_message(sb);
}

std::string format_fullstate(const Game& game, std::size_t self, double version) {
  const World& w = game.world();
  const PlayerState& me = w.player(self);
  const CommandCounts& c = me.counts;
  protocol::FullState fs;
  fs.time = game.time();
  fs.play_mode = play_mode_string(game);
  fs.view_quality = me.high_quality ? "high" : "low";
  fs.view_width = view_width_name(me.view_width);
  fs.counts = {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say};
  if (version >= 18.0) fs.change_focus = c.change_focus;
  fs.score_own = game.referee().score()[0];
  fs.score_opp = game.referee().score()[1];
  if (me.side == 'r') std::swap(fs.score_own, fs.score_opp);
  fs.ball_pos = w.ball().pos;
  fs.ball_vel = w.ball().vel;
  for (const PlayerState& p : w.players()) {
    if (!p.enabled) continue;
    protocol::FullStatePlayer fp;
    fp.side = p.side;
    fp.unum = p.unum;
    fp.goalie = p.goalie;
    fp.pos = p.pos;
    fp.vel = p.vel;
    fp.body = p.body;
    fp.neck = p.neck;
    fp.stamina = p.stamina;
    fp.effort = p.effort;
    fp.recovery = p.recovery;
    fp.capacity = p.capacity;
    fp.tackling = p.tackle_cycles > 0;
    if (version >= 18.0) fp.focus_point = protocol::FocusPoint{p.focus_dist, p.focus_dir};
    fp.kicked = (p.flags & kStateKick) != 0;
    fs.players.push_back(fp);
  }
  return protocol::format_server_message(fs);
}

std::string format_score(const Game& game, char side) {
  protocol::ScoreMessage m{game.time(), game.referee().score()[0], game.referee().score()[1]};
  if (side == 'r') std::swap(m.own, m.opp);
  return protocol::format_server_message(m);
}

namespace {

protocol::LookReply look_reply(const Game& game) {
  const World& w = game.world();
  const double hl = game.params().half_length();
  protocol::LookReply look;
  look.time = game.time();
  look.goal_l = {-hl, 0.0};
  look.goal_r = {hl, 0.0};
  look.ball_pos = w.ball().pos;
  look.ball_vel = w.ball().vel;
  for (const PlayerState& p : w.players()) {
    if (!p.enabled) continue;
    const std::string& team = game.team_name(p.side);
    look.players.push_back({team.empty() ? std::string("null") : team, p.unum, p.goalie, p.pos,
                            p.vel, p.body, p.neck});
  }
  return look;
}

}  // namespace

std::string format_look(const Game& game) {
  return protocol::format_server_message(look_reply(game));
}

std::string format_see_global(const Game& game) {
  protocol::LookReply look = look_reply(game);
  look.see_global = true;
  return protocol::format_server_message(look);
}

}  // namespace icp::sim
