#include "icp/protocol/command_parser.hpp"

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/sexp.hpp"

namespace icp::protocol {
namespace {

constexpr const char* kIllegal = "illegal_command_form";
constexpr const char* kUnknown = "unknown_command";

struct Failure {
  const char* error;
  std::string detail;
};

bool number_at(const SExp& form, std::size_t i, double& out) {
  return i < form.items.size() && form.items[i].is_atom() && parse_number(form.items[i].text, out);
}

/// Checks the argument count of `form` (excluding the head) is in [lo, hi].
bool arity(const SExp& form, std::size_t lo, std::size_t hi) {
  const std::size_t n = form.items.size() - 1;
  return n >= lo && n <= hi;
}

bool all_numbers(const SExp& form, std::vector<double>& out) {
  out.clear();
  for (std::size_t i = 1; i < form.items.size(); ++i) {
    double v = 0.0;
    if (!number_at(form, i, v)) return false;
    out.push_back(v);
  }
  return true;
}

bool is_team_name(const std::string& s) {
  if (s.empty() || s.size() > 15) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::variant<PlayerCommand, Failure> player_command(const SExp& form) {
  if (!form.is_list() || form.items.empty() || !form.items[0].is_atom()) {
    return Failure{kIllegal, "expected (command args...), got " + to_string(form)};
  }
  const std::string& name = form.items[0].text;
  std::vector<double> nums;
  auto bad = [&](const char* what) {
    return Failure{kIllegal, name + ": " + what + " in " + to_string(form)};
  };

  if (name == "dash") {
    if (!arity(form, 1, 2) || !all_numbers(form, nums)) return bad("expects (dash POWER [DIR])");
    return DashCmd{nums[0], nums.size() > 1 ? nums[1] : 0.0};
  }
  if (name == "turn") {
    if (!arity(form, 1, 1) || !all_numbers(form, nums)) return bad("expects (turn MOMENT)");
    return TurnCmd{nums[0]};
  }
  if (name == "kick") {
    if (!arity(form, 2, 2) || !all_numbers(form, nums)) return bad("expects (kick POWER DIR)");
    return KickCmd{nums[0], nums[1]};
  }
  if (name == "move") {
    if (!arity(form, 2, 2) || !all_numbers(form, nums)) return bad("expects (move X Y)");
    return MoveCmd{nums[0], nums[1]};
  }
  if (name == "catch") {
    if (!arity(form, 1, 1) || !all_numbers(form, nums)) return bad("expects (catch DIR)");
    return CatchCmd{nums[0]};
  }
  if (name == "turn_neck") {
    if (!arity(form, 1, 1) || !all_numbers(form, nums)) return bad("expects (turn_neck MOMENT)");
    return TurnNeckCmd{nums[0]};
  }
  if (name == "tackle") {
    double v = 0.0;
    if (!arity(form, 1, 2) || !number_at(form, 1, v)) {
      return bad("expects (tackle POWER_OR_ANGLE [on|off])");
    }
    bool foul = false;
    if (form.items.size() == 3) {
      const std::string& f = form.items[2].text;
      if (form.items[2].is_list() || (f != "on" && f != "off" && f != "true" && f != "false")) {
        return bad("the foul flag must be on, off, true or false");
      }
      foul = f == "on" || f == "true";
    }
    return TackleCmd{v, foul};
  }
  if (name == "say") {
    if (!arity(form, 1, 1) || form.items[1].is_list()) return bad("expects (say MESSAGE)");
    return SayCmd{form.items[1].text};
  }
  if (name == "done") {
    if (!arity(form, 0, 0)) return bad("expects (done)");
    return DoneCmd{};
  }
  if (name == "bye") {
    if (!arity(form, 0, 0)) return bad("expects (bye)");
    return ByeCmd{};
  }
  if (name == "change_view") {
    if (!arity(form, 1, 2) || form.items[1].is_list()) {
      return bad("expects (change_view WIDTH [QUALITY])");
    }
    ChangeViewCmd c{form.items[1].text, form.items.size() > 2 ? form.items[2].text : ""};
    const bool width_ok = c.width == "narrow" || c.width == "normal" || c.width == "wide";
    const bool quality_ok = c.quality.empty() || c.quality == "high" || c.quality == "low";
    if (!width_ok || !quality_ok || (form.items.size() > 2 && form.items[2].is_list())) {
      return bad("unknown view width or quality");
    }
    return c;
  }
  if (name == "init") {
    if (form.items.size() < 2 || !form.items[1].is_atom() || !is_team_name(form.items[1].text)) {
      return bad("expects (init TEAMNAME [(version V)] [(goalie)])");
    }
    InitCmd c{form.items[1].text, 3.0, false};
    for (std::size_t i = 2; i < form.items.size(); ++i) {
      const SExp& opt = form.items[i];
      if (opt.is_form("version") && opt.items.size() == 2 && number_at(opt, 1, c.version)) {
        continue;
      }
      if (opt.is_form("goalie") && opt.items.size() == 1) {
        c.goalie = true;
        continue;
      }
      return bad("unknown option");
    }
    return c;
  }
  if (name == "reconnect") {
    double unum = 0.0;
    if (!arity(form, 2, 2) || !form.items[1].is_atom() || !is_team_name(form.items[1].text) ||
        !number_at(form, 2, unum) || unum < 1 || unum > 11 || unum != static_cast<int>(unum)) {
      return bad("expects (reconnect TEAMNAME UNUM)");
    }
    return ReconnectCmd{form.items[1].text, static_cast<int>(unum)};
  }
  if (name == "change_focus") {
    if (!arity(form, 2, 2) || !all_numbers(form, nums)) {
      return bad("expects (change_focus DIST DIR)");
    }
    return ChangeFocusCmd{nums[0], nums[1]};
  }
  if (name == "sense_body") return SenseBodyCmd{};
  if (name == "score") return ScoreCmd{};
  if (name == "clang") {
    // rcssserver's grammar: (clang (ver MIN MAX)), answered (ok clang (ver MIN MAX)).
    const SExp* ver = form.at(1);
    double lo = 0.0, hi = 0.0;
    if (!arity(form, 1, 1) || !ver->is_form("ver") || ver->items.size() != 3 ||
        !number_at(*ver, 1, lo) || !number_at(*ver, 2, hi)) {
      return bad("expects (clang (ver MIN MAX))");
    }
    return IgnoredCmd{name, {to_string(*ver)}};
  }
  static const char* const kIgnored[] = {"attentionto", "pointto",      "ear",         "synch_see",
                                         "compression", "gaussian_see"};
  for (const char* ign : kIgnored) {
    if (name != ign) continue;
    IgnoredCmd c{name, {}};
    for (std::size_t i = 1; i < form.items.size(); ++i) c.args.push_back(to_string(form.items[i]));
    return c;
  }
  // rcssserver's player parser (a bison grammar) has no unknown_command: a
  // command it does not know is a parse error, illegal_command_form.
  return Failure{kIllegal, "unknown command '" + name + "'"};
}

bool on_off(const SExp& form, bool& out) {
  if (form.items.size() != 2 || !form.items[1].is_atom()) return false;
  if (form.items[1].text == "on") {
    out = true;
    return true;
  }
  if (form.items[1].text == "off") {
    out = false;
    return true;
  }
  return false;
}

std::variant<TrainerCommand, Failure> trainer_command(const SExp& form) {
  if (!form.is_list() || form.items.empty() || !form.items[0].is_atom()) {
    return Failure{kIllegal, "expected (command args...), got " + to_string(form)};
  }
  const std::string& name = form.items[0].text;
  auto bad = [&](const char* what) {
    return Failure{kIllegal, name + ": " + what + " in " + to_string(form)};
  };
  if (name == "init") {
    TrainerInitCmd c;
    for (std::size_t i = 1; i < form.items.size(); ++i) {
      const SExp& opt = form.items[i];
      if (!(opt.is_form("version") && opt.items.size() == 2 && number_at(opt, 1, c.version))) {
        return bad("expects (init [(version V)])");
      }
    }
    return c;
  }
  if (name == "move") {
    if (form.items.size() < 4) return bad("expects (move OBJECT X Y ...)");
    const SExp& obj = form.items[1];
    std::vector<double> nums;
    for (std::size_t i = 2; i < form.items.size(); ++i) {
      double v = 0.0;
      if (!number_at(form, i, v)) return bad("expects numbers after the object");
      nums.push_back(v);
    }
    if (obj.is_form("ball") && obj.items.size() == 1) {
      // rcssserver's coach parser takes 2, 3 or 5 numbers; 4 (our old `X Y VX VY`) is
      // its illegal_command_form, refused here too so a script runs alike on both servers.
      if (nums.size() != 2 && nums.size() != 3 && nums.size() != 5) {
        return bad("expects (move (ball) X Y [DIR [VX VY]])");
      }
      TrainerMoveBallCmd c{nums[0], nums[1], {}, {}, {}};
      if (nums.size() >= 3) c.dir = nums[2];
      if (nums.size() == 5) {
        c.vx = nums[3];
        c.vy = nums[4];
      }
      return c;
    }
    double unum = 0.0;
    if (obj.is_form("player") && obj.items.size() == 3 && !obj.items[1].is_list() &&
        number_at(obj, 2, unum) && unum >= 1 && unum <= 11 && unum == static_cast<int>(unum)) {
      if (nums.size() != 2 && nums.size() != 3 && nums.size() != 5) {
        return bad("expects (move (player TEAM UNUM) X Y [BODY [VX VY]])");
      }
      TrainerMovePlayerCmd c{
          obj.items[1].text, static_cast<int>(unum), nums[0], nums[1], {}, {}, {}};
      if (nums.size() >= 3) c.body = nums[2];
      if (nums.size() == 5) {
        c.vx = nums[3];
        c.vy = nums[4];
      }
      return c;
    }
    return Failure{"illegal_object_form", "move: unknown object " + to_string(obj)};
  }
  if (name == "change_mode") {
    if (form.items.size() != 2 || !form.items[1].is_atom()) return bad("expects (change_mode PM)");
    const auto mode = parse_play_mode(form.items[1].text);
    if (!mode) return Failure{"illegal_mode", "unknown play mode '" + form.items[1].text + "'"};
    return TrainerChangeModeCmd{*mode};
  }
  if (name == "ear" || name == "eye") {
    bool on = false;
    if (!on_off(form, on)) return bad("expects on or off");
    if (name == "ear") return TrainerEarCmd{on};
    return TrainerEyeCmd{on};
  }
  if (form.items.size() != 1) {
    if (name == "start" || name == "look" || name == "recover" || name == "done" || name == "bye") {
      return bad("takes no arguments");
    }
  } else {
    if (name == "start") return TrainerStartCmd{};
    if (name == "look") return TrainerLookCmd{};
    if (name == "recover") return TrainerRecoverCmd{};
    if (name == "done") return TrainerDoneCmd{};
    if (name == "bye") return TrainerByeCmd{};
  }
  return Failure{kUnknown, "unknown trainer command '" + name + "'"};
}

template <typename Command, typename ParseOne>
ParsedMessage<Command> parse_message(std::string_view text, ParseOne parse_one) {
  ParsedMessage<Command> out;
  const SExpReadResult read = read_sexps(text);
  if (!read.ok()) {
    out.error = kIllegal;
    out.detail = read.error;
    return out;
  }
  if (read.forms.empty()) {
    out.error = kIllegal;
    out.detail = "empty message";
    return out;
  }
  for (const SExp& form : read.forms) {
    auto one = parse_one(form);
    if (auto* f = std::get_if<Failure>(&one)) {
      if (out.error.empty()) {
        out.error = f->error;
        out.detail = f->detail;
      }
      continue;
    }
    out.commands.push_back(std::get<Command>(std::move(one)));
  }
  return out;
}

}  // namespace

ParsedMessage<PlayerCommand> parse_player_message(std::string_view text) {
  return parse_message<PlayerCommand>(text, player_command);
}

ParsedMessage<TrainerCommand> parse_trainer_message(std::string_view text) {
  return parse_message<TrainerCommand>(text, trainer_command);
}

}  // namespace icp::protocol
