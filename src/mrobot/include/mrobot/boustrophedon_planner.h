#pragma once
/** @file boustrophedon_planner.h  UUV lawn-mower survey under the water-plane footprint (Sec. 3.2.2). */
#include <vector>

#include "mrobot/world_model.h"
#include "mrobot/uav_spiral_planner.h"
#include "mrobot/waypoint.h"

namespace mrobot {

struct BoustrophedonConfig {
  double swath_width_m = 1.5;          ///< [m] sonar swath width at the hull
  double overlap_pct = 20.0;           ///< [%] overlap of adjacent swaths, [0, 100)
  double depth_clearance_m = 1.0;      ///< [m] vertical stand-off below the keel
  double run_in_m = 0.5;               ///< [m] lanes extend this far beyond the bow and stern
  double acceptance_diameter_m = 0.4;  ///< [m]
  double speed_mps = 0.0;              ///< [m/s] <= 0: cruise
  /** @throws std::invalid_argument naming the bad field (e.g. a negative swath). */
  void validate() const;
  /** Lane spacing [m] = swath (1 - overlap). */
  double laneSpacing() const { return swath_width_m * (1.0 - overlap_pct / 100.0); }
};

/** Lane offsets across the width [m, target frame y] for footprint width width_m. */
std::vector<double> boustrophedonLaneOffsets(double width_m, const BoustrophedonConfig& cfg);

/**
 * Plan lanes parallel to the target's length axis, spaced swath x (1 - overlap), centred on
 * the footprint, at depth draft + depth_clearance, traversed alternately (boustrophedon).
 * @throws std::invalid_argument on a bad config or if the survey depth exceeds the water depth.
 */
WaypointList planUuvBoustrophedon(const TargetVolume& target, const BoustrophedonConfig& cfg, const Environment& env);

/**
 * Fraction [0, 1] of the footprint width covered by the swaths of the lanes in `wps`
 * (sampled), and the minimum overlap [m] between adjacent swaths (output).
 */
double boustrophedonCoverage(const WaypointList& wps, const TargetVolume& target, double swath_width_m,
                             double* min_overlap_m = nullptr);

}  // namespace mrobot
