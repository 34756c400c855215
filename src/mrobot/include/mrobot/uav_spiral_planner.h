#pragma once
/** @file uav_spiral_planner.h  Descending rectangular spiral for UAV photogrammetry (Sec. 3.2.2, Fig. 3.3). */
#include <array>

#include "mrobot/world_model.h"
#include "mrobot/waypoint.h"

namespace mrobot {

/** Parameters of the UAV spiral; the rectangle size is derived, not configured. */
struct UavSpiralConfig {
  double top_altitude_m = 6.0;         ///< [m] altitude of the first (highest) layer
  double layer_step_m = 1.0;           ///< [m] descent between layers
  int layers = 3;                      ///< number of layers (altitudes)
  int waypoints_per_layer = 8;         ///< photo waypoints per layer, evenly along the rectangle
  double fov_fill = 0.85;              ///< use this fraction of the inscribed FOV cone (margin)
  double min_wall_offset_m = 0.3;      ///< [m] camera must be at least this far outside each wall
  double max_wall_offset_m = 1e9;      ///< [m] cap on the offset (keeps close-up views)
  double standoff_m = 1.0;             ///< [m] min 3D clearance from the target box
  double acceptance_diameter_m = 0.5;  ///< [m] waypoint acquired inside this diameter
  double speed_mps = 0.0;              ///< [m/s] <= 0: cruise
  /** @throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** Target volume used for planning: footprint plus freeboard/draft [m]. */
struct TargetVolume {
  Footprint footprint;
  double height_m = 0.2;  ///< freeboard
  double draft_m = 0.2;   ///< below waterline
};

/**
 * Rectangle half-offset beyond the walls at altitude alt_m: the largest offset m such that,
 * from a rectangle corner (L/2+m, W/2+m), every target corner lies inside fov_fill x the
 * inscribed FOV cone at the deck (z = height). Returns a negative value if impossible.
 */
double spiralWallOffset(const TargetVolume& target, const CameraModel& camera, double fov_fill, double alt_m);

/**
 * Plan the descending rectangular spiral: `layers` constant-altitude layers from
 * top_altitude_m down in steps of layer_step_m, each with waypoints_per_layer photo waypoints
 * evenly spaced along a rectangle aligned with the target, whose size follows from the camera
 * FOV, the target length/width/height and the altitude (spiralWallOffset). Successive layers
 * start half a spacing further round, so views interleave.
 * @throws std::invalid_argument if a layer is too low for the FOV, a waypoint violates the
 *         stand-off, or the photos would not see every side of the target.
 */
WaypointList planUavSpiral(const TargetVolume& target, const CameraModel& camera, const UavSpiralConfig& cfg);

/** Faces of the target box: top, +x (bow), -x, +y (port), -y. */
enum class Face { kTop = 0, kPlusX, kMinusX, kPlusY, kMinusY };

/**
 * For each face, how many photo waypoints see it: the whole target box (8 corners) projects
 * inside the image for any UAV yaw (inscribed cone) and the camera lies on the outer side of
 * the face plane.
 */
std::array<int, 5> photoCoverage(const WaypointList& wps, const TargetVolume& target, const CameraModel& camera);

/** True if the whole target box is inside the inscribed FOV cone of a camera at `cam_pos`. */
bool targetInView(const Vec3& cam_pos, const TargetVolume& target, const CameraModel& camera, double fov_fill = 1.0);

}  // namespace mrobot
