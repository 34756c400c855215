#pragma once
// Small independent stand-ins for the sonar equation (Eq. 5.3) and the single-pass payout
// (Eq. 4.24), used by the planner unit tests so they check the planner's logic in isolation
// from the acoustics/search_planner implementations (which have their own tests; the
// integration test in test_collaborative_qlearning_steps.cpp uses the real ones).

#include "tracking_planner/lookahead.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include "vehicle_sims/angles.h"

namespace tracking_planner {
namespace test {
/** Spherical-spreading sonar equation with a 70.86 x 7.6 x 5.5 m prism TS. */
inline SnrFunction prismSnr(double noise_level_db) {
  return [noise_level_db](const Eigen::Vector2d& uuv, const Eigen::Vector2d& target, double heading) {
    const Eigen::Vector2d d = uuv - target;
    const double r = std::max(1.0, d.norm());
    const double los = std::atan2(d.y(), d.x());
    const double aspect = los - heading;
    const double area = 5.5 * (70.86 * std::abs(std::sin(aspect)) + 7.6 * std::abs(std::cos(aspect)));
    const double ts = 10.0 * std::log10(area / (4.0 * vehicle_sims::kPi));
    const double tl = 20.0 * std::log10(r) + 4.72 * r / 1000.0;
    return 190.8 + ts - 2.0 * tl - noise_level_db;
  };
}

/** A monotone, saturating stand-in payout: H(prior) * snr / (1 + snr) [bits]. */
inline PayoutFunction saturatingPayout() {
  return [](double snr, double prior) {
    const double h = -(prior * std::log2(prior) + (1.0 - prior) * std::log2(1.0 - prior));
    return h * snr / (1.0 + snr);
  };
}

using vehicle_sims::wrapAngle;
}  // namespace test
}  // namespace tracking_planner
