#include "icp/protocol/play_mode.hpp"

#include <array>
#include <utility>

namespace icp::protocol {
namespace {

constexpr std::array<std::pair<PlayMode, std::string_view>, 30> kNames{{
    {PlayMode::Null, ""},
    {PlayMode::BeforeKickOff, "before_kick_off"},
    {PlayMode::TimeOver, "time_over"},
    {PlayMode::PlayOn, "play_on"},
    {PlayMode::KickOffL, "kick_off_l"},
    {PlayMode::KickOffR, "kick_off_r"},
    {PlayMode::KickInL, "kick_in_l"},
    {PlayMode::KickInR, "kick_in_r"},
    {PlayMode::FreeKickL, "free_kick_l"},
    {PlayMode::FreeKickR, "free_kick_r"},
    {PlayMode::CornerKickL, "corner_kick_l"},
    {PlayMode::CornerKickR, "corner_kick_r"},
    {PlayMode::GoalKickL, "goal_kick_l"},
    {PlayMode::GoalKickR, "goal_kick_r"},
    {PlayMode::GoalL, "goal_l"},
    {PlayMode::GoalR, "goal_r"},
    {PlayMode::DropBall, "drop_ball"},
    {PlayMode::OffsideL, "offside_l"},
    {PlayMode::OffsideR, "offside_r"},
    {PlayMode::FirstHalfOver, "first_half_over"},
    {PlayMode::FoulChargeL, "foul_charge_l"},
    {PlayMode::FoulChargeR, "foul_charge_r"},
    {PlayMode::BackPassL, "back_pass_l"},
    {PlayMode::BackPassR, "back_pass_r"},
    {PlayMode::FreeKickFaultL, "free_kick_fault_l"},
    {PlayMode::FreeKickFaultR, "free_kick_fault_r"},
    {PlayMode::CatchFaultL, "catch_fault_l"},
    {PlayMode::CatchFaultR, "catch_fault_r"},
    {PlayMode::IndFreeKickL, "indirect_free_kick_l"},
    {PlayMode::IndFreeKickR, "indirect_free_kick_r"},
}};

}  // namespace

std::string_view play_mode_name(PlayMode mode) {
  for (const auto& [m, n] : kNames) {
    if (m == mode) return n;
  }
  return "";
}

std::optional<PlayMode> parse_play_mode(std::string_view name) {
  if (name.empty()) return std::nullopt;
  for (const auto& [m, n] : kNames) {
    if (n == name) return m;
  }
  return std::nullopt;
}

char play_mode_side(PlayMode mode) {
  switch (mode) {
    case PlayMode::KickOffL:
    case PlayMode::KickInL:
    case PlayMode::FreeKickL:
    case PlayMode::CornerKickL:
    case PlayMode::GoalKickL:
    case PlayMode::GoalL:
    case PlayMode::IndFreeKickL:
      return 'l';
    case PlayMode::KickOffR:
    case PlayMode::KickInR:
    case PlayMode::FreeKickR:
    case PlayMode::CornerKickR:
    case PlayMode::GoalKickR:
    case PlayMode::GoalR:
    case PlayMode::IndFreeKickR:
      return 'r';
    default:
      return 0;
  }
}

std::string_view goalie_catch_ball_name(char side) {
  return side == 'r' ? "goalie_catch_ball_r" : "goalie_catch_ball_l";
}

bool is_restart(PlayMode mode) {
  switch (mode) {
    case PlayMode::KickOffL:
    case PlayMode::KickOffR:
    case PlayMode::KickInL:
    case PlayMode::KickInR:
    case PlayMode::FreeKickL:
    case PlayMode::FreeKickR:
    case PlayMode::CornerKickL:
    case PlayMode::CornerKickR:
    case PlayMode::GoalKickL:
    case PlayMode::GoalKickR:
    case PlayMode::IndFreeKickL:
    case PlayMode::IndFreeKickR:
      return true;
    default:
      return false;
  }
}

char offence_side(PlayMode mode) {
  switch (mode) {
    case PlayMode::OffsideL:
    case PlayMode::FoulChargeL:
    case PlayMode::BackPassL:
    case PlayMode::FreeKickFaultL:
    case PlayMode::CatchFaultL:
      return 'l';
    case PlayMode::OffsideR:
    case PlayMode::FoulChargeR:
    case PlayMode::BackPassR:
    case PlayMode::FreeKickFaultR:
    case PlayMode::CatchFaultR:
      return 'r';
    default:
      return 0;
  }
}

}  // namespace icp::protocol
