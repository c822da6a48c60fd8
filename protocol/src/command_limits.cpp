#include "icp/protocol/command_limits.hpp"

#include <cmath>

#include "icp/protocol/number_format.hpp"
#include "icp/protocol/overloaded.hpp"

namespace icp::protocol {
namespace {

using Verdict = std::optional<std::string>;

/// `value` outside [lo, hi] (or not finite: the comparisons then fail).
Verdict outside(const char* command, const char* what, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return std::nullopt;
  return std::string(command) + ": " + what + " " + format_number(value) + " outside " +
         format_number(lo) + ".." + format_number(hi);
}

/// The first verdict that is not empty.
Verdict first(std::initializer_list<Verdict> verdicts) {
  for (const Verdict& v : verdicts) {
    if (v) return v;
  }
  return std::nullopt;
}

/// A position within the field and its margin (the wall of the world).
Verdict off_field(const char* command, double x, double y, const ServerParams& p) {
  const double mx = p.half_length() + p.pitch_margin;
  const double my = p.half_width() + p.pitch_margin;
  return first({outside(command, "x", x, -mx, mx), outside(command, "y", y, -my, my)});
}

Verdict too_fast(const char* command, double vx, double vy, double speed_max) {
  return outside(command, "speed", std::hypot(vx, vy), 0.0, speed_max);
}

}  // namespace

std::optional<std::string> out_of_range(const PlayerCommand& command, const ServerParams& p) {
  return std::visit(
      Overloaded{
          [&](const DashCmd& c) {
            return first({outside("dash", "power", c.power, p.min_dash_power, p.max_dash_power),
                          outside("dash", "direction", c.dir, p.min_dash_angle, p.max_dash_angle)});
          },
          [&](const TurnCmd& c) {
            return outside("turn", "moment", c.moment, p.min_moment, p.max_moment);
          },
          [&](const KickCmd& c) {
            return first({outside("kick", "power", c.power, p.min_power, p.max_power),
                          outside("kick", "direction", c.dir, p.min_moment, p.max_moment)});
          },
          // Own-side coordinates: the field is symmetric, so the same bounds.
          [&](const MoveCmd& c) { return off_field("move", c.x, c.y, p); },
          // rcssserver's min/max_catch_angle: -180..180, the moment range.
          [&](const CatchCmd& c) {
            return outside("catch", "direction", c.dir, p.min_moment, p.max_moment);
          },
          [&](const TurnNeckCmd& c) {
            return outside("turn_neck", "moment", c.moment, p.min_neck_moment, p.max_neck_moment);
          },
          // v12+: the argument is the direction (NormalizeMoment in rcssserver).
          [&](const TackleCmd& c) {
            return outside("tackle", "direction", c.power_or_angle, p.min_moment, p.max_moment);
          },
          // No number that reaches the world: nothing to bound.
          [](const InitCmd&) -> Verdict { return std::nullopt; },
          [](const ReconnectCmd&) -> Verdict { return std::nullopt; },
          [](const ByeCmd&) -> Verdict { return std::nullopt; },
          [](const SayCmd&) -> Verdict { return std::nullopt; },
          [](const DoneCmd&) -> Verdict { return std::nullopt; },
          [](const ChangeViewCmd&) -> Verdict { return std::nullopt; },
          // rcssserver bounds the focus point itself (0..40 m, the view cone).
          [](const ChangeFocusCmd&) -> Verdict { return std::nullopt; },
          [](const SenseBodyCmd&) -> Verdict { return std::nullopt; },
          [](const ScoreCmd&) -> Verdict { return std::nullopt; },
          [](const IgnoredCmd&) -> Verdict { return std::nullopt; },
      },
      command);
}

std::optional<std::string> out_of_range(const TrainerCommand& command, const ServerParams& p) {
  return std::visit(
      Overloaded{
          [&](const TrainerMoveBallCmd& c) {
            return first(
                {off_field("move", c.x, c.y, p),
                 too_fast("move", c.vx.value_or(0.0), c.vy.value_or(0.0), p.ball_speed_max)});
          },
          [&](const TrainerMovePlayerCmd& c) {
            return first(
                {off_field("move", c.x, c.y, p),
                 outside("move", "body", c.body.value_or(0.0), p.min_moment, p.max_moment),
                 too_fast("move", c.vx.value_or(0.0), c.vy.value_or(0.0), p.player_speed_max)});
          },
          [](const TrainerInitCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerChangeModeCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerStartCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerLookCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerRecoverCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerDoneCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerByeCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerEarCmd&) -> Verdict { return std::nullopt; },
          [](const TrainerEyeCmd&) -> Verdict { return std::nullopt; },
      },
      command);
}

}  // namespace icp::protocol
