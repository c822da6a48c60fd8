#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <string>

namespace icp::agent {

/// Leveled logging to stderr: error < warn < info < debug.
class Logger {
 public:
  enum Level { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };
  explicit Logger(Level level = kInfo, std::string prefix = "icp_agent")
      : level_(level), prefix_(std::move(prefix)) {}
  /// "error", "warn", "info" or "debug"; false if unknown.
  static bool parse_level(const std::string& name, Level& out);
  void set_prefix(std::string p) { prefix_ = std::move(p); }
  bool enabled(Level l) const { return l <= level_; }

  template <class... A>
  void log(Level l, fmt::format_string<A...> f, A&&... args) const {
    if (!enabled(l)) return;
    static const char* names[] = {"error", "warn", "info", "debug"};
    std::fprintf(stderr, "%s [%s] %s\n", prefix_.c_str(), names[l],
                 fmt::format(f, std::forward<A>(args)...).c_str());
  }

 private:
  Level level_;
  std::string prefix_;
};

}  // namespace icp::agent
