#pragma once

#include <optional>
#include <string>
#include <vector>

/// rcssserver's `(see TIME OBJECT...)` message (v7+ short names, high view
/// quality) as a value. Distances and directions are relative to the head,
/// as sent: quantised, directions in whole degrees.
namespace icp::protocol {

/// `((NAME ["TEAM" [UNUM [goalie]]]) DIST DIR [DISTCHG DIRCHG [BODY HEAD]])`
struct SeenObject {
  /// The name without parentheses and team: "f c t", "g l", "l r", "b",
  /// "p", or "B", "P", "F", "G" for objects behind that are near.
  std::string name;
  std::optional<std::string> team;  ///< players: the team, when seen
  std::optional<int> unum;          ///< players: the number, when seen
  bool goalie = false;
  double dist = 0.0;
  int dir = 0;
  /// Moving objects near enough: change of distance and direction.
  std::optional<double> dist_chg, dir_chg;
  /// Players seen in full: body and head direction.
  std::optional<int> body_dir, head_dir;
  bool operator==(const SeenObject&) const = default;
};

struct SeeMessage {
  int time = 0;
  std::vector<SeenObject> objects;  ///< in the order sent
  bool operator==(const SeeMessage&) const = default;
};

}  // namespace icp::protocol
