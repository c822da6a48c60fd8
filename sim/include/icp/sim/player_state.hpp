#pragma once

#include <Eigen/Core>

/// Everything the server keeps about one player, in global coordinates
/// (the left team's goal at x = -52.5). Angles in degrees, normalised to
/// (-180, 180]; the neck angle is relative to the body.
namespace icp::sim {

/// Flags of the rcg log's player state word (rcssserver's values).
enum PlayerFlags : unsigned {
  kStateDisable = 0x0,
  kStateStand = 0x1,
  kStateKick = 0x2,
  kStateKickFault = 0x4,
  kStateGoalie = 0x8,
  kStateCatch = 0x10,
  kStateCatchFault = 0x20,
  kStateTackle = 0x1000,
  kStateTackleFault = 0x2000,
  kStateBackPass = 0x4000,
  kStateFreeKickFault = 0x8000,
  kStateFoulCharged = 0x20000,
  kStateYellowCard = 0x40000,
  kStateRedCard = 0x80000,
};

/// A player's cards (rcssserver: a second yellow is a red; a red sends it off).
enum class Card { None, Yellow, Red };

struct CommandCounts {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0, say = 0,
      tackle = 0, change_focus = 0;
};

struct PlayerState {
  char side = 'l';  ///< 'l' or 'r'
  int unum = 1;     ///< 1..11
  bool goalie = false;
  bool enabled = true;  ///< false for an external slot no client holds
  Eigen::Vector2d pos{0.0, 0.0};
  Eigen::Vector2d vel{0.0, 0.0};    ///< metres per cycle
  Eigen::Vector2d accel{0.0, 0.0};  ///< pending, applied at the next step
  double body = 0.0;
  double neck = 0.0;
  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;
  CommandCounts counts;
  unsigned flags = kStateStand;    ///< this cycle's kick/catch flags for the log
  bool body_command_done = false;  ///< one of dash/turn/kick/move/catch this cycle
  bool neck_command_done = false;
  int catch_ban = 0;
  int tackle_cycles = 0;  ///< > 0: frozen after a tackle, no body command works
  int goalie_moves = 0;   ///< moves since the last catch
  int foul_cycles = 0;    ///< > 0: frozen after being fouled intentionally
  Card card = Card::None;
  bool high_quality = true;
  int view_width = 1;  ///< 0 narrow, 1 normal, 2 wide
  double focus_dist = 0.0;  ///< rcssserver 18's focus point: metres from the head
  double focus_dir = 0.0;   ///< degrees relative to the head, within the view cone

  double side_sign() const { return side == 'l' ? 1.0 : -1.0; }
  /// The log's flags of the cards, kept from cycle to cycle.
  unsigned card_flags() const {
    return card == Card::Yellow ? kStateYellowCard : card == Card::Red ? kStateRedCard : 0u;
  }
};

struct BallState {
  Eigen::Vector2d pos{0.0, 0.0};
  Eigen::Vector2d vel{0.0, 0.0};
  Eigen::Vector2d accel{0.0, 0.0};
};

}  // namespace icp::sim
