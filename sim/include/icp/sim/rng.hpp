#pragma once

#include <cstdint>
#include <random>

/// The server's one source of randomness (motion, kick and turn noise,
/// catch probability). Seeded once, it gives the same sequence on every
/// platform: values are built from the raw 64-bit engine output, not from
/// the implementation-defined standard distributions.
namespace icp::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace icp::sim
