#include "icp/agent/server_params.hpp"

#include <string_view>
#include <utility>

#include "icp/agent/sexp.hpp"

namespace icp::agent {

int ServerParams::apply(const Sexp& msg) {
  const std::pair<std::string_view, double ServerParams::*> fields[] = {
      {"ball_size", &ServerParams::ball_size},
      {"ball_decay", &ServerParams::ball_decay},
      {"ball_speed_max", &ServerParams::ball_speed_max},
      {"ball_accel_max", &ServerParams::ball_accel_max},
      {"player_size", &ServerParams::player_size},
      {"player_decay", &ServerParams::player_decay},
      {"player_speed_max", &ServerParams::player_speed_max},
      {"player_accel_max", &ServerParams::player_accel_max},
      {"inertia_moment", &ServerParams::inertia_moment},
      {"kickable_margin", &ServerParams::kickable_margin},
      {"kick_power_rate", &ServerParams::kick_power_rate},
      {"dash_power_rate", &ServerParams::dash_power_rate},
      {"maxpower", &ServerParams::max_power},
      {"minpower", &ServerParams::min_power},
      {"maxmoment", &ServerParams::max_moment},
      {"minmoment", &ServerParams::min_moment},
      {"stamina_max", &ServerParams::stamina_max},
      {"goal_width", &ServerParams::goal_width},
  };
  int used = 0;
  if (!msg.is_list) return 0;
  for (const Sexp& item : msg.items) {
    const Sexp* value = item.at(1);
    if (item.head().empty() || value == nullptr) continue;
    const auto v = value->number();
    if (!v) continue;
    for (const auto& [name, member] : fields) {
      if (item.head() == name) {
        this->*member = *v;
        ++used;
      }
    }
  }
  return used;
}

}  // namespace icp::agent
