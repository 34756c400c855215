#pragma once
/** @file range_simulator.h  Simulated CNA acoustic range (USV -> UUV), seeded noise. */
#include <optional>
#include <random>

#include "mrobot/geometry.h"

namespace mrobot {

class RangeSimulator {
 public:
  struct Config {
    double sigma_m = 0.1;             ///< [m] 1-sigma Gaussian range noise
    double acoustic_range_m = 100.0;  ///< [m] no measurement beyond this slant range
  };
  /** @throws std::invalid_argument if sigma_m <= 0 or acoustic_range_m <= 0. */
  RangeSimulator(const Config& cfg, std::uint64_t seed);
  /**
   * Slant range [m] from the true source to the true receiver positions plus noise
   * (clamped at 0), or nullopt when out of acoustic range.
   */
  std::optional<double> measure(const Vec3& source_true, const Vec3& receiver_true);
  const Config& config() const { return cfg_; }

 private:
  Config cfg_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace mrobot
