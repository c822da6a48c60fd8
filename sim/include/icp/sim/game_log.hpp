#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "icp/protocol/server_params.hpp"
#include "icp/sim/game.hpp"

/// The game log in rcssserver's text rcg format, version 5 (`ULG5`): the
/// parameter lines, then per cycle `(playmode T MODE)` and `(team T L R SL SR)`
/// when they change and one `(show T (pm N) (tm ...) ((b) ...) ((l 1) ...) ...)`
/// line with all 22 player slots, as rcssserver writes them. Every cycle is
/// flushed to the file, so a run that is stopped leaves
/// a complete log. The text depends only on the game state: the same
/// scenario and seed give the same bytes.
namespace icp::sim {

class GameLog {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming the path.
  GameLog(const std::string& path, const protocol::ServerParams& params, bool sync_mode);
  ~GameLog();
  GameLog(const GameLog&) = delete;
  GameLog& operator=(const GameLog&) = delete;

  /// Writes the lines of the game's current cycle.
  void write_cycle(const Game& game, const std::vector<RefereeCall>& calls);

  const std::string& path() const { return path_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  void write(const std::string& line);

  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::array<int, 2> last_score_{-1, -1};
  std::string last_names_;
  int last_mode_ = -1;
};

/// One show line (without newline): exposed for tests.
std::string format_show(const Game& game);

/// What the server counted of its clients' traffic, for the outcome.
struct OutcomeCounts {
  long protocol_errors = 0;
  long oversized_datagrams = 0;  ///< refused for their size (also protocol errors)
  long stray_datagrams = 0;      ///< from a source not entitled to the port
  long dropped_clients = 0;      ///< sync mode: no longer waited for after missed cycles
  long reconnects = 0;           ///< (reconnect ...) accepted
};

/// The outcome JSON text: {"scenario","seed","outcome","cycle","score":[l,r],
/// "ball":[x,y],"ball_vel":[vx,vy],"play_mode","players":[...],
/// "protocol_errors","oversized_datagrams","stray_datagrams","dropped_clients",
/// "reconnects","log"}.
std::string format_outcome(const Game& game, std::uint64_t seed, const std::string& log_path,
                           const OutcomeCounts& counts = {});

}  // namespace icp::sim
