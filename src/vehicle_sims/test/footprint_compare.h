#pragma once
/** @file footprint_compare.h  Test helper: how far apart two footprints are (vehicle_sims' and mrobot's tests). */
#include <algorithm>

#include "vehicle_sims/footprint.h"

namespace vehicle_sims {
namespace test {

/** Largest distance from a corner of `a` to the nearest corner of `b` [m]. */
inline double cornerError(const Footprint& a, const Footprint& b) {
  double e = 0.0;
  for (const auto& c : a.corners()) {
    double best = 1e18;
    for (const auto& q : b.corners()) best = std::min(best, (c - q).norm());
    e = std::max(e, best);
  }
  return e;
}

}  // namespace test
}  // namespace vehicle_sims
