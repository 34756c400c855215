#pragma once
/** @file conversions.h  mrobot core types <-> ROS messages. */
#include <geometry_msgs/Pose.h>
#include <mrobot_msgs/TargetFootprint.h>
#include <mrobot_msgs/Waypoint.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/CameraInfo.h>
#include <visualization_msgs/Marker.h>

#include "mrobot/waypoint.h"
#include "mrobot/world_model.h"
#include "vehicle_sims/ros/conversions.h"

namespace mrobot {

// the world's types <-> messages (vehicle_sims/ros/conversions.h)
using vehicle_sims::fromCameraInfo;
using vehicle_sims::poseFromOdom;
using vehicle_sims::quatFromYaw;
using vehicle_sims::toCameraInfo;
using vehicle_sims::yawOf;

mrobot_msgs::Waypoint toMsg(const Waypoint& w, const ros::Time& stamp, const std::string& frame = "map");
mrobot_msgs::TargetFootprint toMsg(const Footprint& fp, double height_m, double draft_m, const ros::Time& stamp);
nav_msgs::Path toPath(const WaypointList& wps, const ros::Time& stamp, const std::string& frame = "map");
/** An ADD marker in `map` with identity orientation, unit scale and opaque colour alpha. */
visualization_msgs::Marker makeMarker(const std::string& ns, int id, int type, const ros::Time& stamp);

}  // namespace mrobot
