#pragma once

#include <optional>
#include <string>

/// rcssserver's `(sense_body ...)` message (v13+ form) as a value: the
/// body's own senses, relative to the head.
namespace icp::protocol {

/// rcssserver 18's focus point: distance (m) and direction (degrees, relative
/// to the head) of the point the player attends to.
struct FocusPoint {
  double dist = 0.0;
  double dir = 0.0;
  bool operator==(const FocusPoint&) const = default;
};

struct SenseBody {
  int time = 0;
  std::string view_quality = "high";
  std::string view_width = "normal";
  double stamina = 8000.0, effort = 1.0, capacity = 130600.0;
  double speed = 0.0;  ///< metres per cycle
  int speed_dir = 0;   ///< degrees, relative to the head
  int head_angle = 0;  ///< the neck, degrees relative to the body
  /// Commands executed so far, in the message's order.
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_count = 0, move = 0,
      change_view = 0;
  int tackle_expires = 0, tackle_count = 0;
  /// v18+: `(change_focus N)` after the counts and `(focus_point DIST DIR)` at
  /// the end; absent in the v13..v17 form.
  std::optional<int> change_focus;
  std::optional<FocusPoint> focus_point;
  bool operator==(const SenseBody&) const = default;
};

}  // namespace icp::protocol
