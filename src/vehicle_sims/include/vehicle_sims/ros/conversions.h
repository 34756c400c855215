#pragma once
/**
 * @file conversions.h  ROS messages <-> the world's types of vehicle_sims' core (Pose3,
 * CameraModel), shared by the world's nodes and by mrobot's ROS layer.
 */
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>

#include "vehicle_sims/camera_model.h"
#include "vehicle_sims/geometry.h"

namespace vehicle_sims {

/** Yaw [rad] of a quaternion message (ZYX convention). */
double yawOf(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quatFromYaw(double yaw_rad);
/** Pose3 of an odometry message; false if non-finite. */
bool poseFromOdom(const nav_msgs::Odometry& odom, Pose3* out);
sensor_msgs::CameraInfo toCameraInfo(const CameraModel& cam, const ros::Time& stamp, const std::string& frame);
/** Pinhole intrinsics from a CameraInfo (K); @throws std::invalid_argument if unusable. */
CameraModel fromCameraInfo(const sensor_msgs::CameraInfo& info);

}  // namespace vehicle_sims
