#pragma once
/** @file floating_target.h  Floating survey targets and their operating environment (Sec. 3.2.4, 3.3.2). */
#include <string>
#include <vector>

#include "vehicle_sims/footprint.h"
#include "vehicle_sims/param_source.h"

namespace vehicle_sims {

/** One rectangular hull part in the target frame (x along the length axis, z up, waterline 0). */
struct HullPart {
  Vec2 centre{0.0, 0.0};  ///< [m] in the target frame
  double length_m = 1.0;  ///< [m] along target x
  double width_m = 1.0;   ///< [m] along target y
  double z_min_m = -0.2;  ///< [m] keel (negative: below the waterline)
  double z_max_m = 0.2;   ///< [m] top (positive: freeboard)
};

/** A floating target: overall dimensions, true pose, optional hull parts (default one box). */
struct TargetModel {
  std::string name = "barge";
  double length_m = 2.4;        ///< [m] overall length (water plane)
  double width_m = 1.4;         ///< [m] overall width
  double height_m = 0.2;        ///< [m] freeboard above the waterline
  double draft_m = 0.2;         ///< [m] depth below the waterline
  Pose2 pose;                   ///< true pose in `map`
  std::vector<HullPart> parts;  ///< empty: one box length x width x [-draft, height]

  /** Parts to render/measure (the single overall box if `parts` is empty). */
  std::vector<HullPart> effectiveParts() const;
  /** True water-plane footprint (overall bounding rectangle). */
  Footprint footprint() const;
  /** @throws std::invalid_argument naming the first bad field. */
  void validate() const;
};

/** Operating area: a circular tank (Aquatron: 15 m diameter x 4 m) or open water. */
struct Environment {
  std::string name = "aquatron";
  bool bounded = true;         ///< true: circular tank wall at tank_radius_m
  Vec2 centre{0.0, 0.0};       ///< [m] tank centre
  double tank_radius_m = 7.5;  ///< [m]
  double water_depth_m = 4.0;  ///< [m]
  double wall_margin_m = 1.0;  ///< [m] keep vehicles this far from the wall
  /** Origin of the ENU `map` frame (x east, y north) on the Earth, WGS 84 (REP 105). */
  double datum_latitude_deg = 0.0;   ///< [deg]
  double datum_longitude_deg = 0.0;  ///< [deg]

  /** @throws std::invalid_argument naming the bad field. */
  void validate() const;
  /** Distance [m] by which p lies beyond the usable area (radius - margin); <= 0 inside. */
  double excess(const Vec2& p) const;
  /**
   * Check that a target fits: its footprint must lie inside the usable area and its draft
   * above the bottom. @throws std::invalid_argument naming the target dimension.
   */
  void checkTargetFits(const Footprint& fp, double draft_m) const;
};

/**
 * Ground-truth target (`target.name`, `target_truth.*`) rendered by the camera simulator.
 * @throws std::invalid_argument naming the bad or mistyped parameter.
 */
TargetModel loadTargetModel(const ParamSource& p);

}  // namespace vehicle_sims
