#include "vehicle_sims/ros/conversions.h"

#include <cmath>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace vehicle_sims {

double yawOf(const geometry_msgs::Quaternion& q) {
  tf2::Quaternion t;
  tf2::fromMsg(q, t);
  return tf2::getYaw(t);
}

geometry_msgs::Quaternion quatFromYaw(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  return tf2::toMsg(q);
}

bool poseFromOdom(const nav_msgs::Odometry& o, Pose3* out) {
  const auto& p = o.pose.pose.position;
  Pose3 r;
  r.position = Vec3(p.x, p.y, p.z);
  r.yaw_rad = yawOf(o.pose.pose.orientation);
  if (!r.position.allFinite() || !std::isfinite(r.yaw_rad)) return false;
  *out = r;
  return true;
}

sensor_msgs::CameraInfo toCameraInfo(const CameraModel& c, const ros::Time& stamp, const std::string& frame) {
  sensor_msgs::CameraInfo i;
  i.header.stamp = stamp;
  i.header.frame_id = frame;
  i.width = static_cast<unsigned>(c.width_px);
  i.height = static_cast<unsigned>(c.height_px);
  i.distortion_model = "plumb_bob";
  i.D.assign(5, 0.0);
  i.K = {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0};
  i.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  i.P = {c.fx, 0.0, c.cx, 0.0, 0.0, c.fy, c.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return i;
}

CameraModel fromCameraInfo(const sensor_msgs::CameraInfo& i) {
  CameraModel c;
  c.width_px = static_cast<int>(i.width);
  c.height_px = static_cast<int>(i.height);
  c.fx = i.K[0];
  c.fy = i.K[4];
  c.cx = i.K[2];
  c.cy = i.K[5];
  c.validate();
  return c;
}

}  // namespace vehicle_sims
