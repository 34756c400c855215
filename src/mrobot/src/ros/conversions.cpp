#include "mrobot/ros/conversions.h"

#include <cmath>
#include <stdexcept>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace mrobot {

mrobot_msgs::Waypoint toMsg(const Waypoint& w, const ros::Time& stamp, const std::string& frame) {
  mrobot_msgs::Waypoint m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.vehicle = w.vehicle;
  m.index = w.index;
  m.position.x = w.position.x();
  m.position.y = w.position.y();
  m.position.z = w.position.z();
  m.acceptance_radius_m = w.acceptance_radius_m;
  m.speed_mps = w.speed_mps;
  m.photo = w.photo;
  return m;
}

mrobot_msgs::TargetFootprint toMsg(const Footprint& fp, double height_m, double draft_m, const ros::Time& stamp) {
  mrobot_msgs::TargetFootprint m;
  m.header.stamp = stamp;
  m.header.frame_id = "map";
  const auto c = fp.threeCorners();
  for (int i = 0; i < 3; ++i) {
    m.corners[i].x = c[i].x();
    m.corners[i].y = c[i].y();
  }
  m.pose.position.x = fp.centre().x();
  m.pose.position.y = fp.centre().y();
  m.pose.orientation = quatFromYaw(fp.yaw());
  m.length_m = fp.length();
  m.width_m = fp.width();
  m.height_m = height_m;
  m.draft_m = draft_m;
  return m;
}

nav_msgs::Path toPath(const WaypointList& wps, const ros::Time& stamp, const std::string& frame) {
  nav_msgs::Path p;
  p.header.stamp = stamp;
  p.header.frame_id = frame;
  for (const auto& w : wps) {
    geometry_msgs::PoseStamped ps;
    ps.header = p.header;
    ps.pose.position.x = w.position.x();
    ps.pose.position.y = w.position.y();
    ps.pose.position.z = w.position.z();
    ps.pose.orientation.w = 1.0;
    p.poses.push_back(ps);
  }
  return p;
}

visualization_msgs::Marker makeMarker(const std::string& ns, int id, int type, const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = "map";
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0;
  return m;
}

}  // namespace mrobot
