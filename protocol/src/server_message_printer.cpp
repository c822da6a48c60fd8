#include "icp/protocol/server_message_printer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "icp/protocol/number_format.hpp"

namespace icp::protocol {
namespace {

std::string num(double v) { return format_number(v); }

/// rcssserver 18's ` (focus_point DIST DIR)`, with its leading space.
std::string focus(const FocusPoint& f) {
  return " (focus_point " + num(f.dist) + " " + num(f.dir) + ")";
}

struct ServerMessagePrinter {
  std::string operator()(const InitReply& m) const {
    return fmt::format("(init {} {} {})", m.side, m.unum, m.play_mode);
  }
  std::string operator()(const TrainerInitReply&) const { return "(init ok)"; }
  std::string operator()(const ReconnectReply& m) const {
    return fmt::format("(reconnect {} {})", m.side, m.play_mode);
  }
  std::string operator()(const FullState& fs) const {
    // This server has no pointing arms: rcssserver's idle arm.
    std::string s = fmt::format(
        "(fullstate {} (pmode {}) (vmode {} {}) (count {}{}) "
        "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score {} {}) ((b) {} {} {} {})",
        fs.time, fs.play_mode, fs.view_quality, fs.view_width, fmt::join(fs.counts, " "),
        fs.change_focus ? fmt::format(" {}", *fs.change_focus) : std::string(), fs.score_own,
        fs.score_opp, num(fs.ball_pos.x()), num(fs.ball_pos.y()),
        num(fs.ball_vel.x()), num(fs.ball_vel.y()));
    for (const FullStatePlayer& p : fs.players) {
      s += fmt::format(" ((p {} {}{} {}) {} {} {} {} {} {}{} (stamina {} {} {} {}){})", p.side,
                       p.unum, p.goalie ? " g" : "", p.type, num(p.pos.x()), num(p.pos.y()),
                       num(p.vel.x()), num(p.vel.y()), num(p.body), num(p.neck),
                       p.focus_point ? focus(*p.focus_point) : std::string(), num(p.stamina),
                       num(p.effort), num(p.recovery), num(p.capacity),
                       p.tackling ? " t"
                       : p.kicked ? " k"
                                  : "");
    }
    return s + ")";
  }
  std::string operator()(const SenseBody& b) const {
    // No pointing arm, focus, collision or foul in this server: rcssserver's idle values.
    return fmt::format(
        "(sense_body {} (view_mode {} {}) (stamina {} {} {}) (speed {} {}) (head_angle {}) "
        "(kick {}) (dash {}) (turn {}) (say {}) (turn_neck {}) (catch {}) (move {}) "
        "(change_view {}){} (arm (movable 0) (expires 0) (target 0 0) (count 0)) "
        "(focus (target none) (count 0)) (tackle (expires {}) (count {})) (collision none) "
        "(foul (charged 0) (card none)){})",
        b.time, b.view_quality, b.view_width, num(b.stamina), num(b.effort), num(b.capacity),
        num(b.speed), b.speed_dir, b.head_angle, b.kick, b.dash, b.turn, b.say, b.turn_neck,
        b.catch_count, b.move, b.change_view,
        b.change_focus ? fmt::format(" (change_focus {})", *b.change_focus) : std::string(),
        b.tackle_expires, b.tackle_count,
        b.focus_point ? focus(*b.focus_point) : std::string());
  }
  std::string operator()(const Think&) const { return "(think)"; }
  std::string operator()(const ServerParamMessage& m) const { return to_string(m.form); }
  std::string operator()(const HearReferee& m) const {
    if (m.trainer_form) return fmt::format("(hear referee {} {})", m.time, m.message);
    return fmt::format("(hear {} referee {})", m.time, m.message);
  }
  std::string operator()(const HearPlayer& m) const {
    if (m.teammate)
      return fmt::format("(hear {} {} our {} \"{}\")", m.time, m.dir, m.unum, m.message);
    return fmt::format("(hear {} {} opp \"{}\")", m.time, m.dir, m.message);
  }
  std::string operator()(const ScoreMessage& m) const {
    return fmt::format("(score {} {} {})", m.time, m.own, m.opp);
  }
  std::string operator()(const ErrorMessage& m) const { return "(error " + m.word + ")"; }
  std::string operator()(const SeeMessage& m) const {
    std::string s = fmt::format("(see {}", m.time);
    for (const SeenObject& o : m.objects) {
      s += " ((" + o.name;
      if (o.team) s += " \"" + *o.team + "\"";
      if (o.unum) s += fmt::format(" {}", *o.unum);
      if (o.goalie) s += " goalie";
      s += fmt::format(") {} {}", num(o.dist), o.dir);
      // Changes only in pairs, body and head only after them: rcssserver's order.
      if (o.dist_chg && o.dir_chg) {
        s += fmt::format(" {} {}", num(*o.dist_chg), num(*o.dir_chg));
        if (o.body_dir && o.head_dir) s += fmt::format(" {} {}", *o.body_dir, *o.head_dir);
      }
      s += ")";
    }
    return s + ")";
  }
  std::string operator()(const OkReply& m) const {
    switch (m.command) {
      case OkReply::Command::Move:
        return "(ok move)";
      case OkReply::Command::ChangeMode:
        return "(ok change_mode)";
      case OkReply::Command::Start:
        return "(ok start)";
      case OkReply::Command::Recover:
        return "(ok recover)";
    }
    return "(ok)";
  }
  std::string operator()(const OkSwitchReply& m) const {
    return fmt::format("(ok {} {})", m.sense == OkSwitchReply::Sense::Ear ? "ear" : "eye",
                       m.on ? "on" : "off");
  }
  std::string operator()(const LookReply& m) const {
    std::string s = fmt::format("({} {} ((g l) {} {}) ((g r) {} {}) ((b) {} {} {} {})",
                                m.see_global ? "see_global" : "ok look", m.time,
                                num(m.goal_l.x()), num(m.goal_l.y()), num(m.goal_r.x()),
                                num(m.goal_r.y()), num(m.ball_pos.x()), num(m.ball_pos.y()),
                                num(m.ball_vel.x()), num(m.ball_vel.y()));
    for (const LookPlayer& p : m.players) {
      s += fmt::format(" ((p \"{}\" {}{}) {} {} {} {} {} {})", p.team, p.unum,
                       p.goalie ? " goalie" : "", num(p.pos.x()), num(p.pos.y()), num(p.vel.x()),
                       num(p.vel.y()), num(p.body), num(p.neck));
    }
    return s + ")";
  }
  std::string operator()(const OtherMessage& m) const { return "(" + m.head + ")"; }
};

}  // namespace

std::string format_server_message(const ServerMessage& message) {
  return std::visit(ServerMessagePrinter{}, message);
}

}  // namespace icp::protocol
