#include "ros/vehicle_sim_ros.h"

#include "vehicle_sims/waypoint_validation.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace vehicle_sims {

namespace {

geometry_msgs::Quaternion yawToQuat(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  return tf2::toMsg(q);
}

geometry_msgs::TransformStamped transform(const ros::Time& stamp, const std::string& parent, const std::string& child,
                                          double x, double y, double z, double yaw) {
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = stamp;
  tf.header.frame_id = parent;
  tf.child_frame_id = child;
  tf.transform.translation.x = x;
  tf.transform.translation.y = y;
  tf.transform.translation.z = z;
  tf.transform.rotation = yawToQuat(yaw);
  return tf;
}

nav_msgs::Odometry toOdom(const Pose& p, const Twist& t, const ros::Time& stamp, const std::string& frame,
                          const std::string& child) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = frame;
  o.child_frame_id = child;
  o.pose.pose.position.x = p.x;
  o.pose.pose.position.y = p.y;
  o.pose.pose.position.z = p.z;
  o.pose.pose.orientation = yawToQuat(p.yaw);
  // nav_msgs/Odometry twist is expressed in the child (body) frame.
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  o.twist.twist.linear.x = c * t.vx + s * t.vy;
  o.twist.twist.linear.y = -s * t.vx + c * t.vy;
  o.twist.twist.linear.z = t.vz;
  o.twist.twist.angular.z = t.yaw_rate;
  return o;
}

bool finite(const geometry_msgs::Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

Waypoint fromMsg(const mrobot_msgs::Waypoint& m, const std::string& vehicle, const std::string& frame_id,
                 const std::string& field) {
  if (!m.vehicle.empty() && m.vehicle != vehicle)
    throw std::invalid_argument(field + ".vehicle is '" + m.vehicle + "', this simulator is '" + vehicle + "'");
  if (!m.header.frame_id.empty() && m.header.frame_id != frame_id)
    throw std::invalid_argument(field + ".header.frame_id is '" + m.header.frame_id + "', only '" + frame_id +
                                "' is supported");
  Waypoint w;
  w.x = m.position.x;
  w.y = m.position.y;
  w.z = m.position.z;
  w.acceptance_radius_m = m.acceptance_radius_m;
  w.speed_mps = m.speed_mps;
  w.index = m.index;
  w.photo = m.photo;
  validateWaypoint(w, field);  // the check search_sensor_node applies too
  return w;
}

VehicleSimRos::VehicleSimRos(const ros::NodeHandle& nh, const NodeConfig& config)
    : nh_(nh),
      cfg_(config),
      vehicle_(makeVehicle(config.vehicle)),
      child_frame_(config.vehicle.name + "/base_link"),
      odom_frame_(config.vehicle.name + "/odom") {
  usv_speed_cmd_mps_ = cfg_.vehicle.usv.cruise_speed_mps;
  path_.header.frame_id = cfg_.frame_id;

  // REP 105: "odom" is the vehicle's own navigation solution (what a real vehicle gives);
  // the simulated truth goes on "ground_truth/odom", for the world's sensors and evaluation.
  // Latched: a node that starts while the lockstep barrier holds the clock gets the state at
  // once (the state is published once per stamp, see onClock).
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 20, true);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth/odom", 20, true);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100, true);           // as tf2_ros's broadcaster, latched
  path_pub_ = nh_.advertise<nav_msgs::Path>("ground_truth/path", 1, true);  // the true track, for rviz
  reached_pub_ = nh_.advertise<mrobot_msgs::Waypoint>("waypoint_reached", 50);
  // Under lockstep a command topic could be read after the clock has moved on: commands come
  // by service only (a mission still publishes the topics for its record).
  if (!cfg_.lockstep) {
    wp_sub_ = nh_.subscribe("waypoint", 10, &VehicleSimRos::waypointCb, this);
    wps_sub_ = nh_.subscribe("waypoints", 10, &VehicleSimRos::waypointsCb, this);
    range_sub_ = nh_.subscribe("range_fix", 50, &VehicleSimRos::rangeFixCb, this);
  } else {
    step_report_pub_ = nh_.advertise<mrobot_msgs::StepReport>("step_report", 20, true);
    instance_ = ros::WallTime::now().toNSec();
  }
  set_wps_srv_ = nh_.advertiseService("set_waypoints", &VehicleSimRos::setWaypointsSrv, this);
  reset_srv_ = nh_.advertiseService("reset", &VehicleSimRos::resetSrv, this);
  if (vehicle_->type() == VehicleType::Uuv)
    range_fix_srv_ = nh_.advertiseService("apply_range_fix", &VehicleSimRos::applyRangeFixSrv, this);
  if (vehicle_->type() == VehicleType::Usv) {
    if (!cfg_.lockstep) heading_sub_ = nh_.subscribe("cmd_heading", 10, &VehicleSimRos::headingCb, this);
    set_heading_srv_ = nh_.advertiseService("set_heading", &VehicleSimRos::setHeadingSrv, this);
    cmd_vel_sub_ = nh_.subscribe("cmd_vel", 10, &VehicleSimRos::cmdVelCb, this);
  }
  // Under sim time the model steps on each /clock message, onto the absolute step grid
  // (multiples of step_s): every sim is at the same state at the same sim time, whatever its
  // start-up moment, and a clock held by the lockstep barrier at T sees all sims stepped to T.
  if (ros::Time::isSimTime())
    clock_sub_ = nh_.subscribe("/clock", 20, &VehicleSimRos::onClock, this,
                               cfg_.lockstep ? ros::TransportHints().tcpNoDelay() : ros::TransportHints());
  else
    timer_ = nh_.createTimer(ros::Duration(cfg_.step_s), &VehicleSimRos::onTimer, this);
  ROS_INFO_STREAM("vehicle_sim_node: " << toString(vehicle_->type()) << " '" << vehicle_->name() << "' at ("
                                       << vehicle_->truePose().x << ", " << vehicle_->truePose().y << ", "
                                       << vehicle_->truePose().z << "), step " << cfg_.step_s << " s");
}

void VehicleSimRos::onTimer(const ros::TimerEvent&) { stepTo(ros::Time::now()); }

void VehicleSimRos::onClock(const rosgraph_msgs::Clock::ConstPtr& m) {
  // A repeated time is a clock held by its lockstep barrier for a while (sim_clock_node repeats
  // it): repeat the odometry and the step report, for a client that is still waiting for them.
  // The tf of that stamp has gone out already (tf2 takes one transform per stamp), and the
  // repeat does not move the publishing schedule (a mission's events meet that schedule).
  if (started_ && m->clock == last_clock_) {
    publishOdometry(stepped_to_);
    publishStepReport();
  }
  last_clock_ = m->clock;
  stepTo(m->clock);
}

void VehicleSimRos::publishStepReport() {
  if (!cfg_.lockstep || !started_) return;
  mrobot_msgs::StepReport r;
  r.vehicle = vehicle_->name();
  r.stepped_to = stepped_to_;
  r.reached = reached_published_;
  r.instance = instance_;
  step_report_pub_.publish(r);
}

void VehicleSimRos::stepTo(const ros::Time& now) {
  if (now.isZero()) return;
  const ros::Duration step(cfg_.step_s);
  if (!started_ || now + step < stepped_to_) {
    if (started_)
      ROS_WARN_STREAM("vehicle_sim_node " << vehicle_->name() << ": time jumped backwards, restarting the clock");
    if (!started_) resumeIfRestarted(now);
    started_ = true;
    const std::uint64_t step_ns = static_cast<std::uint64_t>(step.toNSec());
    stepped_to_.fromNSec(step_ns > 0 ? now.toNSec() / step_ns * step_ns : now.toNSec());
    last_path_ = ros::Time(0);
    last_path_pub_ = ros::Time(0);
    tf_sent_ = false;  // a clock started again: its stamps start again too
    anchorPublishing(stepped_to_);
    publishState(stepped_to_);
    samplePath(stepped_to_);
    publishPath(stepped_to_);
    publishStepReport();
    return;
  }
  constexpr int kMaxSteps = 100000;
  int n = 0;
  while (stepped_to_ + step <= now + ros::Duration(1e-6) && n < kMaxSteps) {
    vehicle_->step(cfg_.step_s);
    stepped_to_ += step;
    ++n;
    if (vehicle_->pendingReachedEvents() > 0) {
      if (!vehicle_->hasActiveWaypoint()) {  // the plan is done: the path message holds it all
        samplePath(stepped_to_);
        publishPath(stepped_to_);
      }
      publishReached(stepped_to_);
    }
    if ((stepped_to_ - last_path_).toSec() >= cfg_.path_period_s - 1e-9) samplePath(stepped_to_);
    if ((stepped_to_ - last_path_pub_).toSec() >= cfg_.path_publish_period_s - 1e-9) publishPath(stepped_to_);
    // The states go out on the grid anchored at the start (or the last reset), each at its
    // step, whatever the ticks: a tick of several steps publishes each state due in it.
    if (stepped_to_ + ros::Duration(1e-6) >= next_publish_) {  // (no Time - Duration: t may be 0)
      publishState(stepped_to_);
      if (cfg_.publish_period_s <= 0.0)
        next_publish_ = stepped_to_;
      else
        while (next_publish_ <= stepped_to_ + ros::Duration(1e-6))
          next_publish_ += ros::Duration(cfg_.publish_period_s);
    }
  }
  if (n == kMaxSteps) {
    ROS_WARN_STREAM_THROTTLE(5.0, "vehicle_sim_node " << vehicle_->name() << ": fell behind, skipping to now");
    stepped_to_ = now;
    publishState(stepped_to_);
    anchorPublishing(stepped_to_);
  }
  if (n > 0) publishStepReport();  // after the reached events and the states it counts
}

void VehicleSimRos::resumeIfRestarted(const ros::Time& now) {
  if (!cfg_.resume) return;
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam("sim_resume", v) || v.getType() != XmlRpc::XmlRpcValue::TypeStruct) return;
  try {
    const double stamp = static_cast<double>(v["stamp"]);
    if (stamp > now.toSec() + 1e-6) {  // written under an earlier sim clock: another mission's
      ROS_WARN_STREAM("vehicle_sim_node " << vehicle_->name() << ": ignoring a resume pose from sim time " << stamp
                                          << " s (now " << now.toSec() << " s)");
      return;
    }
    Pose p = vehicle_->truePose();
    p.x = static_cast<double>(v["x"]);
    p.y = static_cast<double>(v["y"]);
    p.z = static_cast<double>(v["z"]);
    p.yaw = static_cast<double>(v["yaw"]);
    vehicle_->reset(p);
    ROS_WARN_STREAM("vehicle_sim_node " << vehicle_->name() << ": restarted; resuming from its last published pose ("
                                        << p.x << ", " << p.y << ", " << p.z << ") of sim time " << stamp << " s");
  } catch (const std::exception& e) {
    ROS_WARN_STREAM("vehicle_sim_node " << vehicle_->name()
                                        << ": unusable resume pose, starting at initial_pose: " << e.what());
  }
}

void VehicleSimRos::storeResumePose(const ros::Time& stamp, const Pose& p) {
  const ros::WallTime wall = ros::WallTime::now();
  if (!cfg_.resume || (wall - last_resume_store_).toSec() < 0.1) return;  // a master call: at most 10 Hz wall
  last_resume_store_ = wall;
  XmlRpc::XmlRpcValue v;
  v["x"] = p.x;
  v["y"] = p.y;
  v["z"] = p.z;
  v["yaw"] = p.yaw;
  v["stamp"] = stamp.toSec();
  nh_.setParam("sim_resume", v);
}

VehicleSimRos::~VehicleSimRos() {
  // a clean exit leaves nothing to resume (a stale pose is also ignored by its sim stamp)
  if (cfg_.resume) nh_.deleteParam("sim_resume");
}

void VehicleSimRos::publishState(const ros::Time& stamp) {
  storeResumePose(stamp, vehicle_->truePose());
  if (!tf_sent_ || stamp > last_tf_stamp_) {  // once per stamp: tf2 drops a second transform of a stamp
    tf_sent_ = true;
    last_tf_stamp_ = stamp;
    publishTf(stamp);
  }
  publishOdometry(stamp);
}

void VehicleSimRos::anchorPublishing(const ros::Time& stamp) {
  next_publish_ = stamp + ros::Duration(cfg_.publish_period_s);
}

Pose VehicleSimRos::estimateInOdom() const {
  Pose p = vehicle_->estimatedPose();
  p.x -= fix_offset_.x();
  p.y -= fix_offset_.y();
  return p;
}

void VehicleSimRos::publishTf(const ros::Time& stamp) {
  // The navigation solution split the REP 105 way: <v>/odom -> <v>/base_link is the
  // continuous dead-reckoned pose, map -> <v>/odom the accumulated position fixes; their
  // composition is the vehicle's estimate in map.
  const Pose in_odom = estimateInOdom();
  tf2_msgs::TFMessage tfs;
  tfs.transforms.push_back(transform(stamp, cfg_.frame_id, odom_frame_, fix_offset_.x(), fix_offset_.y(), 0.0, 0.0));
  tfs.transforms.push_back(transform(stamp, odom_frame_, child_frame_, in_odom.x, in_odom.y, in_odom.z, in_odom.yaw));
  tf_pub_.publish(tfs);
}

void VehicleSimRos::publishOdometry(const ros::Time& stamp) {
  const Pose in_odom = estimateInOdom();
  nav_msgs::Odometry odom = toOdom(in_odom, vehicle_->estimatedTwist(), stamp, odom_frame_, child_frame_);
  if (const auto* uuv = dynamic_cast<const Uuv*>(vehicle_.get())) {
    const Eigen::Matrix2d& P = uuv->estimateCovariance();
    odom.pose.covariance[0] = P(0, 0);
    odom.pose.covariance[1] = P(0, 1);
    odom.pose.covariance[6] = P(1, 0);
    odom.pose.covariance[7] = P(1, 1);
  }
  odom_pub_.publish(odom);
  truth_pub_.publish(toOdom(vehicle_->truePose(), vehicle_->trueTwist(), stamp, cfg_.frame_id, child_frame_));
}

void VehicleSimRos::samplePath(const ros::Time& stamp) {
  last_path_ = stamp;
  geometry_msgs::PoseStamped ps;
  ps.header.stamp = stamp;
  ps.header.frame_id = cfg_.frame_id;
  const Pose p = vehicle_->truePose();
  ps.pose.position.x = p.x;
  ps.pose.position.y = p.y;
  ps.pose.position.z = p.z;
  ps.pose.orientation = yawToQuat(p.yaw);
  path_.poses.push_back(ps);
  if (path_.poses.size() > static_cast<std::size_t>(cfg_.path_max_poses))
    path_.poses.erase(path_.poses.begin(), path_.poses.begin() + (path_.poses.size() - cfg_.path_max_poses));
}

void VehicleSimRos::publishPath(const ros::Time& stamp) {
  last_path_pub_ = stamp;
  path_.header.stamp = stamp;
  path_pub_.publish(path_);
}

void VehicleSimRos::publishReached(const ros::Time& stamp) {
  for (const WaypointReached& e : vehicle_->takeReachedEvents()) {
    mrobot_msgs::Waypoint m;
    m.header.stamp = stamp;
    m.header.frame_id = cfg_.frame_id;
    m.vehicle = vehicle_->name();
    m.index = e.waypoint.index;
    m.position.x = e.waypoint.x;
    m.position.y = e.waypoint.y;
    m.position.z = e.waypoint.z;
    m.acceptance_radius_m = e.waypoint.acceptance_radius_m;
    m.speed_mps = e.waypoint.speed_mps;
    m.photo = e.waypoint.photo;
    reached_pub_.publish(m);
    ++reached_published_;
    ROS_DEBUG_STREAM(vehicle_->name() << " reached waypoint " << e.waypoint.index);
  }
}

std::string VehicleSimRos::applyList(const mrobot_msgs::WaypointList& list) {
  try {
    if (!list.vehicle.empty() && list.vehicle != vehicle_->name())
      throw std::invalid_argument("vehicle is '" + list.vehicle + "', this simulator is '" + vehicle_->name() + "'");
    std::vector<Waypoint> wps;
    wps.reserve(list.waypoints.size());
    for (std::size_t i = 0; i < list.waypoints.size(); ++i)
      wps.push_back(
          fromMsg(list.waypoints[i], vehicle_->name(), cfg_.frame_id, "waypoints[" + std::to_string(i) + "]"));
    vehicle_->setWaypoints(std::move(wps));
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

void VehicleSimRos::waypointCb(const mrobot_msgs::Waypoint::ConstPtr& msg) {
  mrobot_msgs::WaypointList l;
  l.waypoints.push_back(*msg);
  const std::string err = applyList(l);
  if (!err.empty()) ROS_WARN_STREAM(vehicle_->name() << ": rejected waypoint: " << err);
}

void VehicleSimRos::waypointsCb(const mrobot_msgs::WaypointList::ConstPtr& msg) {
  const std::string err = applyList(*msg);
  if (!err.empty()) ROS_WARN_STREAM(vehicle_->name() << ": rejected waypoint list: " << err);
}

bool VehicleSimRos::setWaypointsSrv(mrobot_msgs::SetWaypoints::Request& req, mrobot_msgs::SetWaypoints::Response& res) {
  const std::string err = applyList(req.waypoints);
  res.accepted = err.empty();
  res.message = err.empty() ? "accepted " + std::to_string(req.waypoints.waypoints.size()) + " waypoints" : err;
  if (!err.empty()) ROS_WARN_STREAM(vehicle_->name() << ": set_waypoints rejected: " << err);
  return true;
}

bool VehicleSimRos::resetSrv(mrobot_msgs::ResetVehicle::Request& req, mrobot_msgs::ResetVehicle::Response& res) {
  const auto& q = req.pose.orientation;
  const double qn = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!finite(req.pose.position) || !std::isfinite(qn) || qn < 1e-9) {
    res.accepted = false;
    res.message = "pose: position must be finite and orientation a non-zero finite quaternion";
    ROS_WARN_STREAM(vehicle_->name() << ": reset rejected: " << res.message);
    return true;
  }
  Pose p;
  p.x = req.pose.position.x;
  p.y = req.pose.position.y;
  p.z = req.pose.position.z;
  tf2::Quaternion tq;
  tf2::fromMsg(q, tq);
  p.yaw = tf2::getYaw(tq.normalized());
  try {
    vehicle_->reset(p);
    fix_offset_.setZero();
    vehicle_->takeReachedEvents();
    path_.poses.clear();
    res.accepted = true;
    res.message = "reset";
    if (started_) {
      anchorPublishing(stepped_to_);
      publishState(stepped_to_);
      samplePath(stepped_to_);
      publishPath(stepped_to_);
    }
  } catch (const std::invalid_argument& e) {
    res.accepted = false;
    res.message = e.what();
    ROS_WARN_STREAM(vehicle_->name() << ": reset rejected: " << e.what());
  }
  return true;
}

void VehicleSimRos::rangeFixCb(const mrobot_msgs::RangeMeasurement::ConstPtr& msg) {
  if (dynamic_cast<Uuv*>(vehicle_.get()) == nullptr) {
    ROS_DEBUG_STREAM_THROTTLE(10.0, vehicle_->name() << ": range_fix ignored (navigation estimate is the truth)");
    return;
  }
  const std::string err = applyRangeFix(*msg);
  if (!err.empty()) ROS_WARN_STREAM(vehicle_->name() << ": rejected range_fix: " << err);
}

std::string VehicleSimRos::applyRangeFix(const mrobot_msgs::RangeMeasurement& msg) {
  auto* uuv = dynamic_cast<Uuv*>(vehicle_.get());
  if (uuv == nullptr) return "not a UUV (its navigation estimate is the truth)";
  if (!msg.detected) return "";
  if (!finite(msg.source_position) || !std::isfinite(msg.range_m) || !std::isfinite(msg.sigma_m))
    return "non-finite source_position, range_m or sigma_m";
  try {
    const Pose before = uuv->estimatedPose();
    const double innov = uuv->applyRangeFix3d(
        Eigen::Vector3d(msg.source_position.x, msg.source_position.y, msg.source_position.z), msg.range_m, msg.sigma_m);
    const Pose after = uuv->estimatedPose();
    fix_offset_ += Eigen::Vector2d(after.x - before.x, after.y - before.y);  // the fix moves map -> odom
    ROS_DEBUG_STREAM(vehicle_->name() << ": range fix from " << msg.source << ", innovation " << innov << " m");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool VehicleSimRos::applyRangeFixSrv(mrobot_msgs::ApplyRangeFix::Request& req,
                                     mrobot_msgs::ApplyRangeFix::Response& res) {
  res.message = applyRangeFix(req.fix);
  res.accepted = res.message.empty();
  if (!res.accepted) ROS_WARN_STREAM(vehicle_->name() << ": apply_range_fix rejected: " << res.message);
  return true;
}

std::string VehicleSimRos::applyHeading(double heading_rad) {
  auto* usv = dynamic_cast<Usv*>(vehicle_.get());
  if (usv == nullptr) return "not a USV";
  try {
    usv->setHeadingCommand(heading_rad, usv_speed_cmd_mps_);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void VehicleSimRos::headingCb(const std_msgs::Float64::ConstPtr& msg) {
  if (dynamic_cast<Usv*>(vehicle_.get()) == nullptr) return;
  const std::string err = applyHeading(msg->data);
  if (!err.empty()) ROS_WARN_STREAM(vehicle_->name() << ": rejected cmd_heading: " << err);
}

bool VehicleSimRos::setHeadingSrv(mrobot_msgs::SetHeading::Request& req, mrobot_msgs::SetHeading::Response& res) {
  res.message = applyHeading(req.heading_rad);
  res.accepted = res.message.empty();
  if (!res.accepted) ROS_WARN_STREAM(vehicle_->name() << ": set_heading rejected: " << res.message);
  return true;
}

void VehicleSimRos::cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg) {
  auto* usv = dynamic_cast<Usv*>(vehicle_.get());
  if (usv == nullptr) return;
  const double v = msg->linear.x;
  if (!std::isfinite(v) || v < 0.0) {
    ROS_WARN_STREAM(vehicle_->name() << ": rejected cmd_vel: linear.x must be finite and >= 0 (got " << v << ")");
    return;
  }
  usv_speed_cmd_mps_ = std::min(v, cfg_.vehicle.usv.max_speed_mps);
  if (usv->mode() == Usv::Mode::Heading) usv->setHeadingCommand(usv->headingCommand(), usv_speed_cmd_mps_);
}

}  // namespace vehicle_sims
