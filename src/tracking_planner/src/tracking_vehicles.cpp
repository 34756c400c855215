#include "tracking_planner/tracking_vehicles.h"

#include <cmath>

#include "tracking_planner/tracking_lead.h"
#include "tracking_planner/trial_world.h"

namespace tracking_planner {

vehicle_sims::UuvConfig uuvModelConfig(const TrackingMissionConfig& config) {
  vehicle_sims::UuvConfig u;
  const double v = config.uuv_speed_mps > 0.0 ? config.uuv_speed_mps : u.cruise_speed_mps;
  u.cruise_speed_mps = v;
  u.max_speed_mps = v;
  u.min_speed_mps = 0.0;
  u.max_accel_mps2 = 0.2;
  u.max_turn_rate_rad_s = 0.2;
  u.max_depth_rate_mps = 0.5;
  u.max_depth_m = std::max(200.0, config.acoustics.depth_m);
  u.acceptance_radius_m = config.waypoint_acceptance_m;
  u.dead_reckoning.enabled = false;
  u.dead_reckoning.drift_fraction = 0.0;
  u.dead_reckoning.direction_walk_rad_per_sqrt_m = 0.0;
  u.dead_reckoning.initial_sigma_m = 0.0;
  u.validate();
  return u;
}

vehicle_sims::Pose sensorStartPose(const TrackingMissionConfig& config, std::size_t i) {
  vehicle_sims::Pose p;
  p.x = config.sensor_positions.at(i).x();
  p.y = config.sensor_positions.at(i).y();
  p.z = -config.acoustics.depth_m;
  p.yaw = 0.0;
  return p;
}

vehicle_sims::Pose targetStartPose(const TrackingMissionConfig& config) {
  const ScriptedTarget target(config.trajectory, config.target_speed_mps);
  const Eigen::Vector2d s = target.positionAt(0.0);
  vehicle_sims::Pose p;
  p.x = s.x();
  p.y = s.y();
  p.z = -config.acoustics.depth_m;
  p.yaw = target.headingAt(0.0);
  return p;
}

std::vector<vehicle_sims::Waypoint> targetWaypoints(const TrackingMissionConfig& config) {
  const ScriptedTarget target(config.trajectory, config.target_speed_mps);
  const double duration = missionDuration(config);
  constexpr double kRadiusM = 1.0;
  std::vector<double> times;
  if (std::isfinite(target.changeTime()) && target.changeTime() < duration) times.push_back(target.changeTime());
  // Beyond the end point by ten acceptance radii: the target is still under way at the end.
  times.push_back(duration + 10.0 * kRadiusM / config.target_speed_mps);
  std::vector<vehicle_sims::Waypoint> out;
  for (double t : times) {
    const Eigen::Vector2d p = target.positionAt(t);
    vehicle_sims::Waypoint w;
    w.x = p.x();
    w.y = p.y();
    w.z = -config.acoustics.depth_m;
    w.acceptance_radius_m = kRadiusM;
    w.speed_mps = config.target_speed_mps;
    out.push_back(w);
  }
  return out;
}

vehicle_sims::TargetConfig targetModelConfig(const TrackingMissionConfig& config) {
  vehicle_sims::TargetConfig c;
  c.mode = vehicle_sims::TargetConfig::Mode::Waypoints;
  c.speed_mps = config.target_speed_mps;
  c.max_turn_rate_rad_s = 0.0;
  c.acceptance_radius_m = 1.0;
  c.waypoints = targetWaypoints(config);
  c.validate();
  return c;
}

std::vector<vehicle_sims::Waypoint> uuvWaypoints(const TrackingMissionConfig& config,
                                                 const std::vector<Eigen::Vector2d>& list) {
  std::vector<vehicle_sims::Waypoint> out;
  out.reserve(list.size());
  for (const auto& q : list) {
    vehicle_sims::Waypoint w;
    w.x = q.x();
    w.y = q.y();
    w.z = -config.acoustics.depth_m;
    w.acceptance_radius_m = config.waypoint_acceptance_m;
    w.speed_mps = config.uuv_speed_mps;
    out.push_back(w);
  }
  return out;
}

TargetTruth extrapolatedTruth(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double yaw_rad, double stamp_s) {
  TargetTruth truth;
  truth.position_at = [p, v, stamp_s](double t) { return Eigen::Vector2d(p + v * (t - stamp_s)); };
  const double heading = v.norm() > 1e-3 ? std::atan2(v.y(), v.x()) : yaw_rad;
  truth.heading_at = [heading](double) { return heading; };
  return truth;
}

}  // namespace tracking_planner
