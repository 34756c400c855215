#pragma once
/**
 * @file trial_world.h
 * @brief Planar world of the tracking trials: the basin boundary polygon and the scripted
 *        target trajectories of Table 5.3 (constant speed, one heading change at x = x_c).
 */

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace tracking_planner {

/** Simple polygon (vertices in order, not closed) in the `map` plane [m]. */
struct Polygon {
  std::vector<Eigen::Vector2d> vertices;
  /** Even-odd point-in-polygon test. */
  bool contains(const Eigen::Vector2d& p) const;
  /** Throws std::invalid_argument if fewer than 3 vertices or a vertex is not finite. */
  void validate(const std::string& name) const;
};

/** One row of Table 5.3 plus the start/end choices the thesis leaves to the figures. */
struct TrajectorySpec {
  std::string name;                                      ///< "T1", "T2", ...
  Eigen::Vector2d start = Eigen::Vector2d(0.0, 1000.0);  ///< target start [m]
  double initial_heading_deg = 0.0;                      ///< from +x, CCW positive [deg]
  double change_x_m = 4000.0;                            ///< heading change when x reaches this [m]
  double heading_change_deg = 0.0;                       ///< + = port (CCW), - = starboard [deg]
  double end_x_m = 7000.0;                               ///< mission ends when x reaches this [m]
  void validate() const;
};

/** Constant-speed scripted target following a TrajectorySpec. */
class ScriptedTarget {
 public:
  /** @throws std::invalid_argument for a non-positive speed or invalid spec. */
  ScriptedTarget(const TrajectorySpec& spec, double speed_mps);
  /** Position [m] at time t [s] (t <= 0 -> start; after endTime() it keeps moving). */
  Eigen::Vector2d positionAt(double t_s) const;
  /** Heading [rad] at time t [s]. */
  double headingAt(double t_s) const;
  /** Velocity [m/s] at time t [s]. */
  Eigen::Vector2d velocityAt(double t_s) const;
  /** Time of the heading change [s] (inf if x_c is never reached). */
  double changeTime() const { return t_change_; }
  /** Time the target reaches end_x_m [s] (inf if never). */
  double endTime() const { return t_end_; }
  double speed() const { return speed_; }

 private:
  TrajectorySpec spec_;
  double speed_;
  double h0_, h1_;
  double t_change_, t_end_;
  Eigen::Vector2d p_change_;
};

}  // namespace tracking_planner
