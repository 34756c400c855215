#pragma once
/** @file conversions.h  mrobot core types <-> ROS messages. */
#include <geometry_msgs/Pose.h>
#include <mrobot_msgs/TargetFootprint.h>
#include <mrobot_msgs/Waypoint.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/CameraInfo.h>
#include <visualization_msgs/Marker.h>

#include "mrobot/camera_model.h"
#include "mrobot/footprint.h"
#include "mrobot/waypoint.h"

namespace mrobot {

/** Yaw [rad] of a quaternion message (ZYX convention). */
double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quatFromYaw(double yaw_rad);
/** Pose3 of an odometry message; false if non-finite. */
bool poseFromOdom(const nav_msgs::Odometry& odom, Pose3* out);
mrobot_msgs::Waypoint toMsg(const Waypoint& w, const ros::Time& stamp, const std::string& frame = "map");
mrobot_msgs::TargetFootprint toMsg(const Footprint& fp, double height_m, double draft_m, const ros::Time& stamp);
nav_msgs::Path toPath(const WaypointList& wps, const ros::Time& stamp, const std::string& frame = "map");
sensor_msgs::CameraInfo toCameraInfo(const CameraModel& cam, const ros::Time& stamp, const std::string& frame);
/** An ADD marker in `map` with identity orientation, unit scale and opaque colour alpha. */
visualization_msgs::Marker makeMarker(const std::string& ns, int id, int type, const ros::Time& stamp);
/** Pinhole intrinsics from a CameraInfo (K); @throws std::invalid_argument if unusable. */
CameraModel fromCameraInfo(const sensor_msgs::CameraInfo& info);

}  // namespace mrobot
