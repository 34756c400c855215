#include "mrobot/ros/survey_mission_ros.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <cv_bridge/cv_bridge.h>
#include <ros/names.h>
#include <mrobot_msgs/MissionStatus.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <mrobot_msgs/RangePing.h>
#include <mrobot_msgs/SetHeading.h>
#include <mrobot_msgs/SetWaypoints.h>
#include <mrobot_msgs/TargetFootprint.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "mrobot/ros/conversions.h"
#include "mrobot/ros/survey_markers.h"
#include "mrobot/survey_config.h"
#include "vehicle_sims/ros/param_tree.h"

namespace mrobot {

bool SurveyMissionRos::loadConfig() {
  try {
    const ParamSource params = vehicle_sims::paramSource(pnh_);
    mission_ = std::make_unique<SurveyMission>(loadSurveyMissionConfig(params));
    params.get("stale_timeout_s", &stale_timeout_s_);
    params.get("start_delay_s", &start_delay_s_);
    FootprintExtractor::Config ec;
    params.get("footprint.max_saturation", &ec.max_saturation);
    params.get("footprint.min_value", &ec.min_value);
    params.get("footprint.min_area_px", &ec.min_area_px);
    extractor_ = FootprintExtractor(ec);
  } catch (const std::exception& e) {
    mission_.reset();
    fault_ = e.what();
    ROS_ERROR_STREAM_NAMED("survey", "mrobot survey: invalid configuration, the mission will not start: " << fault_);
    publishStatus(ros::Time::now());
    releaseClockOnFault();
    return false;
  }
  return true;
}

bool SurveyMissionRos::readVehicleNames() {
  // Each role's vehicle name (its topic namespace and the `vehicle` of its waypoints):
  // ~vehicle_names/{uav,usv,uuv}, the role itself by default. Topics are relative.
  const ParamSource params = vehicle_sims::paramSource(pnh_);
  for (const std::string role : {"uav", "usv", "uuv"}) {
    std::string name = role, why;
    try {
      params.get("vehicle_names." + role, &name);
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (why.empty() && (name.empty() || !ros::names::validate(name, why)))
      why = "~vehicle_names/" + role + " '" + name + "' is not a valid name";
    if (!why.empty()) {
      ROS_ERROR_STREAM_NAMED("survey", "mrobot survey: " << why << "; the mission will not start");
      mission_.reset();
      fault_ = why;
      publishStatus(ros::Time::now());
      releaseClockOnFault();
      return false;
    }
    io_[role].name = name;
  }
  return true;
}

void SurveyMissionRos::subscribeCamera(image_transport::ImageTransport& it, const std::string& uav) {
  // under lockstep every frame is counted (the camera renders ahead of the mission): none dropped
  image_sub_ = it.subscribe(
      uav + "/camera/image_raw", lockstep_ ? 100 : 2,
      [this](const sensor_msgs::ImageConstPtr& m) {
        image_ = m;
        ++images_received_;
        if (lockstep_ && pending_) lockstepTick();  // the step waiting for this image goes on
      },
      ros::VoidPtr(), image_transport::TransportHints("raw", hints_));
  info_sub_ = nh_.subscribe<sensor_msgs::CameraInfo>(
      uav + "/camera/camera_info", 2, [this](const sensor_msgs::CameraInfoConstPtr& m) {
        try {
          info_camera_ = fromCameraInfo(*m);
        } catch (const std::invalid_argument& e) {
          ROS_WARN_STREAM_THROTTLE_NAMED(10.0, "survey", "mrobot survey: ignoring camera_info: " << e.what());
        }
      });
}

void SurveyMissionRos::onVehicleOdom(const std::string& v, const nav_msgs::Odometry& m) {
  nav_msgs::Odometry in_map;
  std::string why;
  if (!map_odom_.toMap(m, &in_map, &why)) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "survey", "mrobot survey: " << io_[v].name << "/odom ignored: " << why);
    return;
  }
  Pose3 p;
  if (!poseFromOdom(in_map, &p)) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "survey", "mrobot survey: non-finite " << io_[v].name << "/odom ignored");
    return;
  }
  // A held lockstep clock makes the simulator repeat its state (carrying a range fix applied
  // meanwhile, or not, depending on wall time): the first message of each step counts.
  if (lockstep_ && io_[v].est && m.header.stamp == io_[v].est_stamp) return;
  if (io_[v].est) io_[v].distance_m += (p.position - io_[v].est->position).norm();
  io_[v].est = p;
  io_[v].est_stamp = m.header.stamp;
  if (v == "uav") {
    uav_history_.emplace_back(m.header.stamp, p);
    while (uav_history_.size() > 100) uav_history_.pop_front();
  }
  if (lockstep_) lockstepTick();  // the event waiting for this state runs at once
}

void SurveyMissionRos::connectVehicle(const std::string& v) {
  VehicleIo& io = io_[v];
  // the vehicle's own navigation solution (REP 105), through tf2 into map
  io.est_sub = nh_.subscribe<nav_msgs::Odometry>(
      io.name + "/odom", 10, [this, v](const nav_msgs::OdometryConstPtr& m) { onVehicleOdom(v, *m); },
      ros::VoidConstPtr(), hints_);
  io.reached_sub = nh_.subscribe<mrobot_msgs::Waypoint>(
      io.name + "/waypoint_reached", 20,
      [this, v](const mrobot_msgs::WaypointConstPtr& m) {
        if (lockstep_) ++lock_[v].reached_received;
        if (mission_) mission_->notifyWaypointReached(v, m->index);
      },
      ros::VoidConstPtr(), hints_);
  // A (re)started simulator subscribes again: send it the waypoint in progress (under
  // lockstep the simulators take waypoints by service and a restart shows in their reports).
  io.wp_pub =
      nh_.advertise<mrobot_msgs::Waypoint>(io.name + "/waypoint", 10, [this, v](const ros::SingleSubscriberPublisher&) {
        if (mission_ && !lockstep_) mission_->requestResend(v);
      });
  plan_pubs_[v] = nh_.advertise<nav_msgs::Path>("survey/plan/" + io.name, 1, true);
  io.stop_pub = nh_.advertise<mrobot_msgs::WaypointList>(io.name + "/waypoints", 1);
}

SurveyMissionRos::SurveyMissionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  status_pub_ = pnh_.advertise<mrobot_msgs::MissionStatus>("status", 10, true);
  initRunState(pnh_);
  readNodeParams();
  status_timer_ = nh_.createTimer(ros::Duration(1.0), &SurveyMissionRos::onStatusTimer, this);
  if (!loadConfig() || !readVehicleNames()) return;
  const std::string uav = io_["uav"].name, usv = io_["usv"].name, uuv = io_["uuv"].name;
  image_transport::ImageTransport it(nh_);
  if (lockstep_) hints_ = ros::TransportHints().tcpNoDelay();  // small messages, no Nagle delay per event
  subscribeCamera(it, uav);

  for (const std::string v : {"uav", "usv", "uuv"}) connectVehicle(v);
  heading_pub_ = nh_.advertise<std_msgs::Float64>(usv + "/cmd_heading", 10);
  // CNA ranging: mrobot asks the USV modem to ping; the range the UUV receives (from the
  // world's range channel) tells the CNA error model that a fix was delivered.
  ping_pub_ = nh_.advertise<std_msgs::Header>("survey/cna_ping", 10);
  range_sub_ = nh_.subscribe<mrobot_msgs::RangeMeasurement>(
      uuv + "/range_fix", 20,
      [this](const mrobot_msgs::RangeMeasurementConstPtr& m) {
        ++range_msgs_;
        if (!mission_ || !m->detected || !std::isfinite(m->range_m)) return;
        mission_->notifyRangeFix(true);
        ++range_fixes_;
      },
      ros::VoidConstPtr(), hints_);
  footprint_pub_ = nh_.advertise<mrobot_msgs::TargetFootprint>("survey/footprint", 1, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("survey/markers", 1);
  photo_pub_ = it.advertise("survey/photos", 10, true);  // latched: a late viewer sees the last photo

  if (lockstep_)
    setupLockstep();
  else
    timer_ = nh_.createTimer(ros::Duration().fromNSec(period_ns_), &SurveyMissionRos::onTimer, this);
  marker_timer_ = nh_.createTimer(ros::Duration(1.0), &SurveyMissionRos::onMarkerTimer, this);
  ROS_INFO_STREAM_NAMED(
      "survey", "mrobot survey: target reported at ("
                    << mission_->config().reported_position.x() << ", " << mission_->config().reported_position.y()
                    << "), USV mode " << toString(mission_->config().usv_mode) << ", initial survey altitude "
                    << mission_->initialSurveyAltitude() << " m" << (lockstep_ ? ", lockstep with the sim clock" : ""));
}

void SurveyMissionRos::onTimer(const ros::TimerEvent&) { stepAt(ros::Time::now()); }

void SurveyMissionRos::stepAt(const ros::Time& now) {
  if (const std::optional<MissionCommands> cmd = stepMission(now)) finishStep(*cmd, now);
}

std::optional<MissionCommands> SurveyMissionRos::stepMission(const ros::Time& now) {
  if (now.isZero() || !mission_) return std::nullopt;
  if (!stepping()) return std::nullopt;  // waiting for a start, paused or aborted (the status timer reports it)
  if (first_tick_.isZero()) first_tick_ = now;
  if ((now - first_tick_).toSec() < start_delay_s_) return std::nullopt;  // e.g. let a test attach first
  TeamObs obs;
  VehicleObs* slots[3] = {&obs.uav, &obs.usv, &obs.uuv};
  int k = 0;
  for (const char* v : {"uav", "usv", "uuv"}) {
    const VehicleIo& io = io_[v];
    VehicleObs& o = *slots[k++];
    o.valid = io.est.has_value() && (now - io.est_stamp).toSec() < stale_timeout_s_;
    if (io.est) o.pose = *io.est;
  }
  try {
    return mission_->step(now.toSec(), obs);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM_THROTTLE_NAMED(5.0, "survey", "mrobot survey: mission step failed: " << e.what());
    return std::nullopt;
  }
}

void SurveyMissionRos::finishStep(const MissionCommands& cmd, const ros::Time& now) {
  execute(cmd, now);
  if (cmd.status_changed || mission_->state() != last_state_) {
    last_state_ = mission_->state();
    publishStatus(now);
  }
  if (cmd.footprint_needed) tryFootprint(now);
  if (mission_->state() != last_state_) {  // footprint accepted: every state is published
    last_state_ = mission_->state();
    publishStatus(now);
  }
}

void SurveyMissionRos::execute(const MissionCommands& cmd, const ros::Time& now) {
  if (cmd.usv_heading_rad) {  // before the waypoints: a waypoint always wins over a heading
    std_msgs::Float64 h;
    h.data = *cmd.usv_heading_rad;
    heading_pub_.publish(h);  // under lockstep for the record only: the simulator takes it by service
    if (lockstep_) {
      mrobot_msgs::SetHeading srv;
      srv.request.heading_rad = h.data;
      if (!lock_["usv"].heading_srv.call(srv) || !srv.response.accepted)
        ROS_WARN_STREAM("mrobot survey: the USV did not take its heading: " << srv.response.message);
    }
  }
  if (cmd.cna_ping) {
    std_msgs::Header h;
    h.stamp = now;
    h.frame_id = io_["usv"].name;
    ping_pub_.publish(h);
    if (lockstep_) pingLockstep(now);
  }
  for (const auto& w : cmd.waypoints) {
    const auto it = io_.find(w.vehicle);
    if (it == io_.end()) continue;
    mrobot_msgs::Waypoint msg = toMsg(w, now);
    msg.vehicle = it->second.name;
    it->second.wp_pub.publish(msg);
    if (lockstep_) {
      // Synchronous hand-over: the simulator has the waypoint before the clock moves on.
      mrobot_msgs::SetWaypoints srv;
      srv.request.waypoints.header = msg.header;
      srv.request.waypoints.vehicle = it->second.name;
      srv.request.waypoints.waypoints.push_back(msg);
      if (!lock_[w.vehicle].wp_srv.call(srv) || !srv.response.accepted)
        ROS_WARN_STREAM_NAMED("survey", "mrobot survey: " << w.vehicle << " did not take waypoint " << w.index << ": "
                                                          << srv.response.message);
    }
    ROS_DEBUG_STREAM_NAMED("survey", "mrobot survey: " << w.vehicle << " -> waypoint " << w.index);
  }
  for (const auto& p : cmd.photos) {
    if (image_ && std::abs((image_->header.stamp - now).toSec()) < 2.0) {
      photo_pub_.publish(image_);
      ROS_INFO_STREAM_NAMED("survey", "mrobot survey: photo at UAV waypoint " << p.index);
    } else {
      ROS_WARN_STREAM_NAMED("survey", "mrobot survey: no recent camera image for photo waypoint " << p.index);
    }
  }
  // New plans (footprint accepted, rendezvous) -> publish paths once per state change.
  const unsigned sig = static_cast<unsigned>(mission_->state());
  if (sig != plans_published_) {
    plans_published_ = sig;
    publishPlans(now);
  }
}

std::optional<Pose3> SurveyMissionRos::uavPoseAt(const ros::Time& stamp) const {
  std::optional<Pose3> best;
  double best_dt = 0.5;  // [s] accept poses within this of the image stamp
  for (const auto& [t, p] : uav_history_) {
    const double dt = std::abs((t - stamp).toSec());
    if (dt <= best_dt) {
      best_dt = dt;
      best = p;
    }
  }
  return best;
}

void SurveyMissionRos::tryFootprint(const ros::Time& now) {
  if (!image_ || image_->header.stamp <= image_used_) return;
  image_used_ = image_->header.stamp;
  const auto pose = uavPoseAt(image_->header.stamp);
  if (!pose) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "survey", "mrobot survey: no UAV pose near the image stamp; waiting");
    return;
  }
  try {
    const cv_bridge::CvImageConstPtr cv = cv_bridge::toCvCopy(image_, "bgr8");
    const CameraModel cam = info_camera_ ? *info_camera_ : mission_->config().camera;
    const Footprint fp = extractor_.extract(cv->image, cam, *pose, mission_->config().reported_height_m);
    std::string err;
    if (mission_->submitFootprint(fp, &err)) {
      footprint_pub_.publish(toMsg(fp, mission_->config().reported_height_m, mission_->config().reported_draft_m, now));
      ROS_INFO_STREAM_NAMED("survey", "mrobot survey: " << mission_->message());
    } else {
      ROS_ERROR_STREAM_THROTTLE_NAMED(5.0, "survey", "mrobot survey: footprint rejected: " << err);
    }
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, "survey", "mrobot survey: footprint extraction failed: " << e.what());
  }
}

void SurveyMissionRos::publishStatus(const ros::Time& now) {
  mrobot_msgs::MissionStatus s;
  s.header.stamp = now;
  s.header.frame_id = "map";
  s.mission = "survey";
  if (!mission_) {
    s.state = "FAULT";
    s.message = "invalid configuration: " + fault_;
    finishStatus(s);
    status_pub_.publish(s);
    return;
  }
  s.state = toString(mission_->state());
  s.progress = static_cast<float>(mission_->progress());
  s.waypoint_index = mission_->acquiredCount();
  s.waypoint_count = mission_->totalCount();
  s.replans = mission_->footprintRejections();
  // What mRobot can know: the CNA's modelled 1-sigma error of the UUV (no ground truth here).
  s.error_m = mission_->cna().modelledError("uuv");
  s.fixes = static_cast<std::uint32_t>(range_fixes_);
  // what each vehicle reported travelling (bag_report --check recomputes it from the bag)
  std::ostringstream travelled;
  travelled << std::fixed << std::setprecision(2) << mission_->message() << "; travelled";
  for (const auto& [name, io] : io_) travelled << " " << name << " " << io.distance_m << " m";
  s.message = travelled.str();
  finishStatus(s);
  status_pub_.publish(s);
}

void SurveyMissionRos::stopVehicles() {
  for (auto& [role, io] : io_) {
    mrobot_msgs::WaypointList stop;  // an empty list: the vehicle stops (hovers, drifts to rest)
    stop.header.stamp = ros::Time::now();
    stop.header.frame_id = "map";
    stop.vehicle = io.name;
    io.stop_pub.publish(stop);
  }
}

void SurveyMissionRos::resumeVehicles() {
  if (!mission_) return;
  for (const auto& [role, io] : io_) mission_->requestResend(role);  // the waypoint in progress
}

std::vector<std::string> SurveyMissionRos::vehicles() const {
  std::vector<std::string> v;
  for (const auto& [role, io] : io_) v.push_back(io.name);
  return v;
}

std::string SurveyMissionRos::linkTopic() const {
  const auto it = io_.find("uuv");
  return it == io_.end() ? "" : it->second.name + "/range_fix";
}

void SurveyMissionRos::publishStatusNow() { publishStatus(ros::Time::now()); }

void SurveyMissionRos::onStatusTimer(const ros::TimerEvent&) { publishStatus(ros::Time::now()); }

void SurveyMissionRos::publishPlans(const ros::Time& now) {
  for (const char* v : {"uav", "usv", "uuv"}) {
    const WaypointList& sp = mission_->surveyPlan(v);
    plan_pubs_[v].publish(toPath(sp.empty() ? mission_->plan(v) : sp, now));
  }
}

void SurveyMissionRos::onMarkerTimer(const ros::TimerEvent&) {
  if (!mission_ || marker_pub_.getNumSubscribers() == 0) return;
  MarkerInputs in;
  in.uav = io_["uav"].est;
  in.usv = io_["usv"].est;
  in.uuv = io_["uuv"].est;
  in.target_height_m = mission_->config().reported_height_m;
  in.target_draft_m = mission_->config().reported_draft_m;
  marker_pub_.publish(makeSurveyMarkers(*mission_, in, ros::Time::now()));
}

void SurveyMissionRos::readNodeParams() {
  const ParamSource params = vehicle_sims::paramSource(pnh_);
  params.get("lockstep", &lockstep_);
  params.get("hold_client", &hold_client_);
  params.get("camera_client", &camera_client_);
  params.get("vehicle_step_s", &vehicle_step_s_);
  if (!(std::isfinite(vehicle_step_s_) && vehicle_step_s_ > 0.0))
    vehicle_sims::configError(params.where("vehicle_step_s"), "must be finite and > 0");
  double period = 0.1;
  params.get("update_period_s", &period);
  if (!(std::isfinite(period) && period > 0.0))
    vehicle_sims::configError(params.where("update_period_s"), "must be finite and > 0");
  period_ns_ = std::llround(period * 1e9);
  if (lockstep_ && hold_client_.empty()) vehicle_sims::configError(params.where("hold_client"), "must not be empty");
}

void SurveyMissionRos::setupLockstep() {
  hold_.advertise(nh_, hold_client_);
  hold_sub_ = nh_.subscribe<mrobot_msgs::ClockHold>(
      "sim_clock/hold", 100,
      [this](const mrobot_msgs::ClockHold::ConstPtr& m) {
        if (m->client != camera_client_) return;
        camera_until_ = m->until;
        camera_published_ = m->published;
      },
      ros::VoidConstPtr(), hints_);
  for (const std::string v : {"uav", "usv", "uuv"}) {
    LockstepIo& l = lock_[v];
    l.report_sub = nh_.subscribe<mrobot_msgs::StepReport>(
        io_[v].name + "/step_report", 20, [this, v](const mrobot_msgs::StepReport::ConstPtr& m) { onStepReport(v, m); },
        ros::VoidConstPtr(), hints_);
    l.wp_srv = nh_.serviceClient<mrobot_msgs::SetWaypoints>(io_[v].name + "/set_waypoints");
  }
  lock_["usv"].heading_srv = nh_.serviceClient<mrobot_msgs::SetHeading>(io_["usv"].name + "/set_heading");
  ping_srv_ = nh_.serviceClient<mrobot_msgs::RangePing>("survey/range_ping");
  // Polls on wall time: the clock waits for this node, so a sim-time timer would never fire.
  wall_timer_ = nh_.createWallTimer(ros::WallDuration(0.001), [this](const ros::WallTimerEvent&) { lockstepTick(); });
}

void SurveyMissionRos::releaseClockOnFault() {
  if (!lockstep_) return;
  // A rejected configuration never stalls the simulation: a latched release for the clock.
  hold_.advertise(nh_, hold_client_);
  publishHold(ros::TIME_MAX);
}

void SurveyMissionRos::onStepReport(const std::string& v, const mrobot_msgs::StepReport::ConstPtr& m) {
  LockstepIo& l = lock_[v];
  if (l.reported && m->instance != l.report.instance) {
    // A restarted simulator: its count starts again, and it needs the waypoint in progress.
    ROS_WARN_STREAM("mrobot survey: the " << v << " simulator restarted; sending its waypoint again");
    l.reached_received = 0;
    if (mission_) mission_->requestResend(v);
  }
  l.report = *m;
  l.reported = true;
  lockstepTick();  // the event waiting for this report runs at once
}

void SurveyMissionRos::publishHold(const ros::Time& until) { hold_.hold(until); }

bool SurveyMissionRos::lockstepConnected() {
  if (image_sub_.getNumPublishers() == 0 || range_sub_.getNumPublishers() == 0 || camera_until_.isZero()) return false;
  for (auto& [v, io] : io_)
    if (io.est_sub.getNumPublishers() == 0 || io.reached_sub.getNumPublishers() == 0 || !lock_[v].reported)
      return false;
  return ping_srv_.exists() && lock_["usv"].heading_srv.exists();
}

bool SurveyMissionRos::inputsReady(const ros::Time& t) {
  const auto step_ns = static_cast<std::uint64_t>(std::llround(vehicle_step_s_ * 1e9));
  ros::Time grid;
  grid.fromNSec(t.toNSec() / step_ns * step_ns);
  for (auto& [v, io] : io_) {
    const LockstepIo& l = lock_[v];
    if (!io.est || io.est_stamp < grid) return false;
    if (!l.reported || l.report.stepped_to < grid || l.reached_received < l.report.reached) return false;
  }
  // the camera has taken every frame due by t (its images are awaited when a step uses one)
  if (camera_until_ <= t) return false;
  return deliveries_.empty() || deliveries_.front() > t;
}

void SurveyMissionRos::pingLockstep(const ros::Time& t) {
  mrobot_msgs::RangePing srv;
  srv.request.header.stamp = t;
  srv.request.header.frame_id = "usv";
  // The channel answers once it has the vehicles' states at t (the clock is held at t meanwhile).
  for (;;) {
    if (!ros::ok() || !ping_srv_.call(srv)) {
      ROS_WARN_STREAM("mrobot survey: the range channel did not answer the ping at " << t.toSec() << " s");
      return;
    }
    if (srv.response.ready) break;
    publishHold(t);
    ros::WallDuration(0.0002).sleep();
  }
  if (srv.response.delivered) deliveries_.push_back(srv.response.deliver_time);
}

void SurveyMissionRos::lockstepTick() {
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;
  if (!mission_) {
    publishHold(ros::TIME_MAX);  // a faulty configuration never stalls the simulation
    return;
  }
  if (!lockstep_started_) {
    // Hold the clock at its start until every input is connected (and a moment more, so that
    // the publishers have taken the connections): nothing due may be lost.
    if (!lockstepConnected()) {
      connected_since_ = ros::WallTime();
      publishHold(ros::Time(0, 1));
      return;
    }
    if (connected_since_.isZero()) connected_since_ = ros::WallTime::now();
    if ((ros::WallTime::now() - connected_since_).toSec() < 0.5) {
      publishHold(ros::Time(0, 1));
      return;
    }
    lockstep_started_ = true;
    const auto p = static_cast<std::uint64_t>(period_ns_);
    next_event_.fromNSec((now.toNSec() / p + 1) * p);
  }
  // Ranges received: their deliveries no longer hold the clock.
  while (!deliveries_.empty() && range_msgs_ > range_msgs_matched_) {
    deliveries_.pop_front();
    ++range_msgs_matched_;
  }
  if (pending_) {
    // a step that uses the camera's image waits, with the clock held at its time, until every
    // frame taken by then has arrived (the camera renders them while the clock goes on)
    if (images_received_ < camera_published_) {
      publishHold(pending_time_);
      return;
    }
    const MissionCommands cmd = *pending_;
    pending_.reset();
    finishStep(cmd, pending_time_);
    publishHold(deliveries_.empty() ? next_event_ : std::min(next_event_, deliveries_.front()));
    return;
  }
  const ros::Time until = deliveries_.empty() ? next_event_ : std::min(next_event_, deliveries_.front());
  if (now < next_event_ || !inputsReady(next_event_)) {
    publishHold(until);
    return;
  }
  const ros::Time t = next_event_;
  next_event_.fromNSec(t.toNSec() + static_cast<std::uint64_t>(period_ns_));
  if (const std::optional<MissionCommands> cmd = stepMission(t)) {
    if ((cmd->footprint_needed || !cmd->photos.empty()) && images_received_ < camera_published_) {
      pending_ = cmd;
      pending_time_ = t;
      publishHold(t);
      return;
    }
    finishStep(*cmd, t);
  }
  publishHold(deliveries_.empty() ? next_event_ : std::min(next_event_, deliveries_.front()));
}

}  // namespace mrobot
