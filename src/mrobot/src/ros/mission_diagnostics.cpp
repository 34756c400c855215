#include "mrobot/ros/mission_diagnostics.h"

#include "vehicle_sims/ros/param_tree.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace mrobot {

MissionDiagnostics::MissionDiagnostics(ros::NodeHandle nh, const ros::NodeHandle& pnh, const std::string& mission,
                                       const std::vector<std::string>& vehicles, const std::string& link_topic,
                                       std::function<bool()> mission_ended)
    : updater_(nh, pnh), mission_ended_(std::move(mission_ended)) {
  const vehicle_sims::ParamSource params = vehicle_sims::paramSource(pnh);
  params.get("diagnostics.odom_stale_s", &odom_stale_s_);
  params.get("diagnostics.link_timeout_s", &link_timeout_s_);
  if (!std::isfinite(odom_stale_s_) || odom_stale_s_ <= 0.0)
    vehicle_sims::configError(params.where("diagnostics.odom_stale_s"), "must be > 0");
  if (!std::isfinite(link_timeout_s_) || link_timeout_s_ <= 0.0)
    vehicle_sims::configError(params.where("diagnostics.link_timeout_s"), "must be > 0");
  updater_.setHardwareID("mrobot/" + mission);
  for (const std::string& v : vehicles) {
    auto f = std::make_unique<Feed>();
    f->name = v;
    Feed* fp = f.get();
    f->sub = nh.subscribe<nav_msgs::Odometry>(v + "/odom", 10, [fp](const nav_msgs::Odometry::ConstPtr&) {
      fp->last = ros::Time::now();
      ++fp->count;
    });
    updater_.add(v + " odometry",
                 [this, fp](diagnostic_updater::DiagnosticStatusWrapper& st) { odometryStatus(st, *fp); });
    odom_.push_back(std::move(f));
  }
  if (!link_topic.empty()) {
    link_ = std::make_unique<Feed>();
    link_->name = link_topic;
    Feed* fp = link_.get();
    link_->sub = nh.subscribe<mrobot_msgs::RangeMeasurement>(link_topic, 100,
                                                             [fp](const mrobot_msgs::RangeMeasurement::ConstPtr& m) {
                                                               fp->last = ros::Time::now();
                                                               ++fp->count;
                                                               ++fp->recent;
                                                               if (m->detected) ++fp->recent_detected;
                                                             });
    updater_.add("acoustic link", [this](diagnostic_updater::DiagnosticStatusWrapper& st) { linkStatus(st); });
  }
  timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
    if (started_.isZero()) started_ = ros::Time::now();
    updater_.force_update();
  });
}

void MissionDiagnostics::odometryStatus(diagnostic_updater::DiagnosticStatusWrapper& st, const Feed& f) const {
  st.add("topic", f.sub.getTopic());
  st.add("messages", f.count);
  if (f.last.isZero()) {
    st.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no odometry received");
    return;
  }
  const double age = (ros::Time::now() - f.last).toSec();
  st.add("age [s sim]", age);
  if (age > odom_stale_s_)
    st.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "stale odometry: %.1f s old (limit %.1f s)", age,
                odom_stale_s_);
  else
    st.summary(diagnostic_msgs::DiagnosticStatus::OK, "fresh");
}

void MissionDiagnostics::linkStatus(diagnostic_updater::DiagnosticStatusWrapper& st) {
  Feed& f = *link_;
  st.add("topic", f.sub.getTopic());
  st.add("messages", f.count);
  st.add("detections since the last report", f.recent_detected);
  const ros::Time now = ros::Time::now();
  const ros::Time since = f.last.isZero() ? started_ : f.last;
  const double quiet = since.isZero() ? 0.0 : (now - since).toSec();
  st.add("quiet for [s sim]", quiet);
  if (mission_ended_ && mission_ended_())
    st.summary(diagnostic_msgs::DiagnosticStatus::OK, "idle: the mission has ended");
  else if (quiet > link_timeout_s_)
    st.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "acoustic link lost: nothing for %.0f s (limit %.0f s)",
                quiet, link_timeout_s_);
  else if (f.recent > 0 && f.recent_detected == 0)
    st.summary(diagnostic_msgs::DiagnosticStatus::WARN, "acoustic link degraded: no detection in the last reports");
  else
    st.summary(diagnostic_msgs::DiagnosticStatus::OK, f.count == 0 ? "waiting for the first message" : "up");
  f.recent = f.recent_detected = 0;
}

}  // namespace mrobot
