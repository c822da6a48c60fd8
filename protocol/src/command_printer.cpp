#include "icp/protocol/command_printer.hpp"

#include "icp/protocol/number_format.hpp"

namespace icp::protocol {
namespace {

std::string num(double v) { return format_exact(v); }

/// Appends " VALUE" (appending, not operator+: GCC 12 misreports -Wrestrict there).
void append(std::string& s, double v) {
  s += ' ';
  s += num(v);
}

struct PlayerPrinter {
  std::string operator()(const InitCmd& c) const {
    return "(init " + c.team + " (version " + num(c.version) + ")" + (c.goalie ? " (goalie)" : "") +
           ")";
  }
  std::string operator()(const ReconnectCmd& c) const {
    return "(reconnect " + c.team + " " + std::to_string(c.unum) + ")";
  }
  std::string operator()(const ByeCmd&) const { return "(bye)"; }
  std::string operator()(const DashCmd& c) const {
    return "(dash " + num(c.power) + " " + num(c.dir) + ")";
  }
  std::string operator()(const TurnCmd& c) const { return "(turn " + num(c.moment) + ")"; }
  std::string operator()(const KickCmd& c) const {
    return "(kick " + num(c.power) + " " + num(c.dir) + ")";
  }
  std::string operator()(const MoveCmd& c) const {
    return "(move " + num(c.x) + " " + num(c.y) + ")";
  }
  std::string operator()(const CatchCmd& c) const { return "(catch " + num(c.dir) + ")"; }
  std::string operator()(const TurnNeckCmd& c) const { return "(turn_neck " + num(c.moment) + ")"; }
  std::string operator()(const TackleCmd& c) const {
    return "(tackle " + num(c.power_or_angle) + (c.foul ? " on)" : ")");
  }
  std::string operator()(const SayCmd& c) const { return "(say \"" + c.message + "\")"; }
  std::string operator()(const DoneCmd&) const { return "(done)"; }
  std::string operator()(const ChangeViewCmd& c) const {
    return "(change_view " + c.width + (c.quality.empty() ? "" : " " + c.quality) + ")";
  }
  std::string operator()(const ChangeFocusCmd& c) const {
    return "(change_focus " + num(c.dist) + " " + num(c.dir) + ")";
  }
  std::string operator()(const SenseBodyCmd&) const { return "(sense_body)"; }
  std::string operator()(const ScoreCmd&) const { return "(score)"; }
  std::string operator()(const IgnoredCmd& c) const {
    std::string s = "(" + c.name;
    for (const std::string& a : c.args) s += " " + a;
    return s + ")";
  }
};

struct TrainerPrinter {
  std::string operator()(const TrainerInitCmd& c) const {
    return "(init (version " + num(c.version) + "))";
  }
  std::string operator()(const TrainerMoveBallCmd& c) const {
    std::string s = "(move (ball) " + num(c.x) + " " + num(c.y);
    // rcssserver's form: a velocity comes after a direction (0 when none was given).
    if (c.dir || (c.vx && c.vy)) append(s, c.dir.value_or(0.0));
    if (c.vx && c.vy) {
      append(s, *c.vx);
      append(s, *c.vy);
    }
    return s + ")";
  }
  std::string operator()(const TrainerMovePlayerCmd& c) const {
    std::string s =
        "(move (player " + c.team + " " + std::to_string(c.unum) + ") " + num(c.x) + " " + num(c.y);
    if (c.body) append(s, *c.body);
    if (c.body && c.vx && c.vy) {
      append(s, *c.vx);
      append(s, *c.vy);
    }
    return s + ")";
  }
  std::string operator()(const TrainerChangeModeCmd& c) const {
    return "(change_mode " + std::string(play_mode_name(c.mode)) + ")";
  }
  std::string operator()(const TrainerStartCmd&) const { return "(start)"; }
  std::string operator()(const TrainerLookCmd&) const { return "(look)"; }
  std::string operator()(const TrainerRecoverCmd&) const { return "(recover)"; }
  std::string operator()(const TrainerDoneCmd&) const { return "(done)"; }
  std::string operator()(const TrainerByeCmd&) const { return "(bye)"; }
  std::string operator()(const TrainerEarCmd& c) const {
    return std::string("(ear ") + (c.on ? "on" : "off") + ")";
  }
  std::string operator()(const TrainerEyeCmd& c) const {
    return std::string("(eye ") + (c.on ? "on" : "off") + ")";
  }
};

}  // namespace

std::string format_command(const PlayerCommand& command) {
  return std::visit(PlayerPrinter{}, command);
}

std::string format_command(const TrainerCommand& command) {
  return std::visit(TrainerPrinter{}, command);
}

}  // namespace icp::protocol
