#include "mrobot/range_simulator.h"

#include <algorithm>
#include <stdexcept>

namespace mrobot {

RangeSimulator::RangeSimulator(const Config& cfg, std::uint64_t seed) : cfg_(cfg), rng_(seed) {
  if (!(cfg.sigma_m > 0.0)) throw std::invalid_argument("range.sigma_m must be > 0");
  if (!(cfg.acoustic_range_m > 0.0)) throw std::invalid_argument("range.acoustic_range_m must be > 0");
}

std::optional<double> RangeSimulator::measure(const Vec3& s, const Vec3& r) {
  if (!s.allFinite() || !r.allFinite()) return std::nullopt;
  const double d = (r - s).norm();
  if (d > cfg_.acoustic_range_m) return std::nullopt;
  return std::max(0.0, d + cfg_.sigma_m * noise_(rng_));
}

}  // namespace mrobot
