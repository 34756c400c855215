#pragma once
/**
 * @file tracking_vehicles.h
 * @brief How a tracking trial maps onto vehicle_sims' models, shared by the batch world
 *        (TrackingMission) and the ROS scenario (tracking_scenario_node + vehicle_sim_node
 *        with config/tracking/{uuv,target}_ros.yaml): UUV limits, start poses, the target's
 *        waypoint list (Table 5.3 legs) and the channel's view of the target.
 */

#include <Eigen/Core>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/config.h"
#include "vehicle_sims/types.h"

namespace tracking_planner {

/** [s] integration step of the vehicle models (step_s of config/tracking/uuv_ros.yaml and target_ros.yaml). */
constexpr double kVehicleStepS = 0.2;

/**
 * UUV model of a tracking trial: cruise = max speed = the trial's UUV speed, the surge and
 * turn-rate limits of config/tracking/uuv_ros.yaml (0.2 m/s^2, 0.2 rad/s), dead reckoning off
 * (the thesis's tracking chapter assumes the UUVs know their positions).
 */
vehicle_sims::UuvConfig uuvModelConfig(const TrackingMissionConfig& config);

/** Start pose of sensor i: its trial position at the acoustic depth, heading east. */
vehicle_sims::Pose sensorStartPose(const TrackingMissionConfig& config, std::size_t i);

/** Start pose of the target: the trajectory's start at the acoustic depth and heading. */
vehicle_sims::Pose targetStartPose(const TrackingMissionConfig& config);

/**
 * The target's legs as a waypoint list at the trial's speed: the heading-change point (if
 * reached within the mission), then a point on the last leg beyond where the target is at
 * the mission's end (the waypoint model stops at its last waypoint; the target must still be
 * moving at the last sample).
 */
std::vector<vehicle_sims::Waypoint> targetWaypoints(const TrackingMissionConfig& config);

/** Target model config: waypoint mode over targetWaypoints(), instantaneous turns. */
vehicle_sims::TargetConfig targetModelConfig(const TrackingMissionConfig& config);

/** A team plan's list for one UUV as vehicle waypoints (acoustic depth, trial speed). */
std::vector<vehicle_sims::Waypoint> uuvWaypoints(const TrackingMissionConfig& config,
                                                 const std::vector<Eigen::Vector2d>& list);

/**
 * The channel's view of the target from its latest state report (position p [m], velocity v
 * [m/s] and yaw [rad] at time stamp_s [s]): constant-velocity extrapolation. Used by the
 * batch world and by acoustic_channel_node alike.
 */
TargetTruth extrapolatedTruth(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double yaw_rad, double stamp_s);

}  // namespace tracking_planner
