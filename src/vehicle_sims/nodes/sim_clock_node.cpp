// Publishes /clock: sim time advances by ~step_s per tick, ticks are paced on wall time so
// that sim time runs at ~rate x real time. ~max_duration_s > 0 stops after that much sim time.
// The ticks are ~start_s + k ~step_s (k >= 1), except the first, at ~start_s + ~first_tick_s
// (default ~step_s; smaller: the nodes start at that time whatever the step).
//
// ~hold_for_recorder (node name) and ~hold_for_topics (space-separated topic names): sim time
// does not start until that node (the mission's rosbag recorder) subscribes to every listed
// topic and each of them has a publisher, so the bag holds the whole mission from t = start.
// ~hold_timeout_s bounds the wait in wall seconds; past it the clock starts anyway and says
// which topics were not ready (a missing recorder never stalls a mission).
//
// Lockstep barrier (optional): with ~lockstep_clients (names), the clock never passes the `until`
// of any listed client's latest mrobot_msgs/ClockHold on `sim_clock/hold` (relative: the
// barrier of the clock's own namespace, where its mission's clients publish); a client not heard
// from yet holds the clock at its first tick. Clients repeat their hold (about once a wall
// second) while the clock waits on them; one silent for ~lockstep_timeout_s of wall time
// (0 = forever) is left out of the barrier with an error until it speaks again, so a dead
// client cannot freeze the simulation. With clients, the rate is a ceiling. /clock is latched, and
// a time held for more than 50 ms of wall time is repeated every 50 ms.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <mrobot_msgs/ClockHold.h>
#include <ros/master.h>
#include <ros/ros.h>

#include "vehicle_sims/process_lifetime.h"
#include "vehicle_sims/ros/param_tree.h"
#include "vehicle_sims/master_watch.h"
#include <rosgraph_msgs/Clock.h>
#include <xmlrpcpp/XmlRpcValue.h>

namespace {

using TopicNodes = std::map<std::string, std::set<std::string>>;

/** The master's publishers and subscribers per topic; false when the master cannot be asked. */
bool systemState(TopicNodes& pubs, TopicNodes& subs) {
  XmlRpc::XmlRpcValue req, res, payload;
  req[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", req, res, payload, false)) return false;
  if (payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() < 2) return false;
  const auto fill = [](XmlRpc::XmlRpcValue& list, TopicNodes& out) {
    for (int i = 0; i < list.size(); ++i) {
      std::set<std::string>& nodes = out[static_cast<std::string>(list[i][0])];
      for (int j = 0; j < list[i][1].size(); ++j) nodes.insert(static_cast<std::string>(list[i][1][j]));
    }
  };
  fill(payload[0], pubs);
  fill(payload[1], subs);
  return true;
}

/**
 * Blocks until `recorder` subscribes to every topic and each has a publisher. A recorder that
 * is not subscribed after timeout_s, or topics still without a publisher 5 s after the
 * recorder subscribed to all (a topic published later is recorded anyway), end the wait with
 * a message naming them.
 */
void holdForRecorder(const std::string& recorder, const std::vector<std::string>& topics, double timeout_s) {
  constexpr double kPublisherGraceS = 5.0;
  const ros::WallTime t0 = ros::WallTime::now();
  ros::WallTime all_subscribed;
  std::vector<std::string> unsubscribed, unpublished;
  while (ros::ok()) {
    TopicNodes pubs, subs;
    unsubscribed.clear();
    unpublished.clear();
    if (systemState(pubs, subs)) {
      for (const auto& t : topics) {
        if (subs.count(t) == 0 || subs[t].count(recorder) == 0)
          unsubscribed.push_back(t);
        else if (pubs.count(t) == 0 || pubs[t].empty())
          unpublished.push_back(t);
      }
    } else {
      unsubscribed.emplace_back("(master not reachable)");
    }
    const ros::WallTime now = ros::WallTime::now();
    if (unsubscribed.empty() && all_subscribed.isZero()) all_subscribed = now;
    if (unsubscribed.empty() && (unpublished.empty() || (now - all_subscribed).toSec() > kPublisherGraceS)) {
      // let the recorder's connections to the publishers complete before time starts
      ros::WallDuration(0.5).sleep();
      std::ostringstream os;
      for (const auto& t : unpublished) os << " " << t;
      if (unpublished.empty())
        ROS_INFO_STREAM("sim_clock_node: " << recorder << " records all " << topics.size()
                                           << " topics; starting sim time");
      else
        ROS_WARN_STREAM("sim_clock_node: " << recorder << " records all " << topics.size()
                                           << " topics; starting sim time, still without a publisher:" << os.str());
      return;
    }
    if ((now - t0).toSec() > timeout_s) break;
    ros::WallDuration(0.1).sleep();
  }
  std::ostringstream os;
  for (const auto& m : unsubscribed) os << " " << m;
  ROS_ERROR_STREAM("sim_clock_node: " << recorder << " not subscribed after " << timeout_s
                                      << " s; starting sim time anyway, the bag may miss the start of:" << os.str());
}

struct Client {
  std::int64_t until_ns = -1;  ///< -1: not heard from yet
  ros::WallTime waiting_since;
  bool waiting = false;
  bool dropped = false;  ///< timed out; re-admitted by its next message
};

/** The node's parameters (see the top of this file). */
struct ClockParams {
  double step_s = 0.01, rate = 1.0, max_duration_s = 0.0, start_s = 0.0, lockstep_timeout_s = 30.0;
  double first_tick_s = 0.0, hold_timeout_s = 30.0;
  std::vector<std::string> lockstep_clients;
  std::string recorder, hold_topics;
};

/** Reads the parameters; throws std::invalid_argument naming the first bad one. */
ClockParams readParams(const ros::NodeHandle& pnh) {
  ClockParams p;
  const vehicle_sims::ParamSource s = vehicle_sims::paramSource(pnh);
  s.get("hold_for_recorder", &p.recorder);
  s.get("hold_for_topics", &p.hold_topics);
  s.get("hold_timeout_s", &p.hold_timeout_s);
  s.get("step_s", &p.step_s);
  s.get("rate", &p.rate);
  s.get("max_duration_s", &p.max_duration_s);
  s.get("start_s", &p.start_s);
  p.first_tick_s = p.step_s;
  s.get("first_tick_s", &p.first_tick_s);
  s.get("lockstep_clients", &p.lockstep_clients);
  s.get("lockstep_timeout_s", &p.lockstep_timeout_s);
  const auto require = [](bool ok, const std::string& name, const std::string& rule, double got) {
    if (ok) return;
    std::ostringstream os;
    os << "~" << name << " must be " << rule << " (got " << got << ")";
    throw std::invalid_argument(os.str());
  };
  require(std::isfinite(p.step_s) && p.step_s > 0.0, "step_s", "> 0", p.step_s);
  require(std::isfinite(p.rate) && p.rate > 0.0, "rate", "> 0", p.rate);
  require(std::isfinite(p.max_duration_s) && p.max_duration_s >= 0.0, "max_duration_s", ">= 0", p.max_duration_s);
  std::ostringstream tick_rule;
  tick_rule << "in (0, ~step_s = " << p.step_s << "]";
  require(std::isfinite(p.first_tick_s) && p.first_tick_s > 0.0 && p.first_tick_s <= p.step_s, "first_tick_s",
          tick_rule.str(), p.first_tick_s);
  require(std::isfinite(p.start_s) && p.start_s >= 0.0, "start_s", ">= 0", p.start_s);
  require(std::isfinite(p.hold_timeout_s) && p.hold_timeout_s >= 0.0, "hold_timeout_s", ">= 0", p.hold_timeout_s);
  require(std::isfinite(p.lockstep_timeout_s) && p.lockstep_timeout_s >= 0.0, "lockstep_timeout_s", ">= 0",
          p.lockstep_timeout_s);
  for (const auto& c : p.lockstep_clients)
    if (c.empty()) throw std::invalid_argument("~lockstep_clients must not contain an empty name");
  return p;
}

/**
 * The clock: ticks of a fixed grid paced on wall time (an absolute schedule, so no drift from
 * sleep jitter), never past the lockstep barrier, with a rate diagnostic.
 */
class SimClock {
 public:
  SimClock(ros::NodeHandle& nh, const ClockParams& p)
      : p_(p),
        step_ns_(std::llround(p.step_s * 1e9)),
        start_ns_(std::llround(p.start_s * 1e9)),
        first_tick_ns_(start_ns_ + std::llround(p.first_tick_s * 1e9)),
        max_ns_(std::llround(p.max_duration_s * 1e9)),
        wall_period_(p.step_s / p.rate),
        diag_(nh) {
    for (const auto& c : p.lockstep_clients) clients_[c] = Client();
    // Latched: a node that starts while the clock is held gets the held time on connecting.
    pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
    if (!clients_.empty())
      hold_sub_ = nh.subscribe<mrobot_msgs::ClockHold>(
          "sim_clock/hold", 100, [this](const mrobot_msgs::ClockHold::ConstPtr& m) { onHold(*m); }, ros::VoidConstPtr(),
          ros::TransportHints().tcpNoDelay());  // a hold per event: no Nagle delay
    // Diagnostics (/diagnostics, once a wall second): the achieved rate of sim time against the
    // requested one. Held by a lockstep client, the clock is as fast as its slowest client.
    diag_.setHardwareID("sim_clock");
    diag_.add("sim clock rate", [this](diagnostic_updater::DiagnosticStatusWrapper& st) { rateStatus(st); });
  }

  /** Runs until ros::ok() turns false or ~max_duration_s of sim time has been published. */
  void run() {
    ROS_INFO_STREAM("sim_clock_node: step "
                    << p_.step_s << " s, rate " << p_.rate << "x real time"
                    << (clients_.empty() ? ""
                                         : ", lockstep with " + std::to_string(clients_.size()) + " hold client(s)"));
    anchor_wall_ = diag_wall_ = diag_next_ = ros::WallTime::now();
    while (ros::ok()) {
      ros::spinOnce();
      ++diag_loops_;
      if (held_) ++diag_held_loops_;
      if (ros::WallTime::now() >= diag_next_) {
        diag_next_ += ros::WallDuration(1.0);
        diag_.force_update();
      }
      const ros::WallTime wall_now = ros::WallTime::now();
      const std::int64_t next_tick_ns = published_ns_ < 0 ? first_tick_ns_ : gridTick(ticks_ + 1);  // never t = 0
      // The first tick is always published (nodes need a valid time to start and to speak).
      const std::int64_t target_ns = published_ns_ < 0 ? next_tick_ns : std::min(next_tick_ns, barrierLimit(wall_now));
      if (target_ns <= published_ns_) {  // held by a client
        whileHeld(wall_now);
        continue;
      }
      if (!publishTick(target_ns)) break;
    }
  }

 private:
  std::int64_t gridTick(long long k) const { return start_ns_ + static_cast<std::int64_t>(k) * step_ns_; }

  void onHold(const mrobot_msgs::ClockHold& m) {
    auto it = clients_.find(m.client);
    if (it == clients_.end()) {
      ROS_WARN_STREAM_THROTTLE(5.0, "sim_clock_node: ignoring a hold from unknown client '" << m.client << "'");
      return;
    }
    if (it->second.dropped) ROS_WARN_STREAM("sim_clock_node: hold client '" << m.client << "' is back");
    it->second.until_ns = static_cast<std::int64_t>(m.until.toNSec());
    it->second.waiting = false;
    it->second.dropped = false;
  }

  /** The barrier: the least `until` of the clients still in it; a client that has held the
   *  clock in silence for ~lockstep_timeout_s of wall time is dropped from it. */
  std::int64_t barrierLimit(const ros::WallTime& wall_now) {
    std::int64_t limit_ns = std::numeric_limits<std::int64_t>::max();
    for (auto& [name, c] : clients_) {
      if (c.dropped) continue;
      const std::int64_t u = c.until_ns < 0 ? first_tick_ns_ : c.until_ns;  // unheard: hold at the first tick
      if (published_ns_ >= 0 && u <= published_ns_) {
        // Clients repeat their hold while the clock waits on them; silence means a dead client.
        if (!c.waiting) {
          c.waiting = true;
          c.waiting_since = wall_now;
        } else if (p_.lockstep_timeout_s > 0.0 && (wall_now - c.waiting_since).toSec() > p_.lockstep_timeout_s) {
          ROS_ERROR_STREAM("sim_clock_node: hold client '" << name << "' kept the clock at " << published_ns_ * 1e-9
                                                           << " s without a word for " << p_.lockstep_timeout_s
                                                           << " s of wall time; going on without it");
          c.dropped = true;
          continue;
        }
      }
      limit_ns = std::min(limit_ns, u);
    }
    return limit_ns;
  }

  /** Repeats the held time while a hold lasts: the simulators repeat their state for a client
   *  still waiting for it. Not at once: most holds end within a millisecond, and every repeat
   *  is a message to every node. */
  void whileHeld(const ros::WallTime& wall_now) {
    constexpr double kHoldRepeatS = 0.05;  // [s] wall time between repeats of a held time
    if (!held_) {
      last_repeat_ = wall_now;
    } else if ((wall_now - last_repeat_).toSec() >= kHoldRepeatS) {
      pub_.publish(clk_);
      last_repeat_ = wall_now;
    }
    held_ = true;
    ros::WallDuration(0.0002).sleep();
  }

  /** Publishes `target_ns` and sleeps to the next tick's wall time; false at ~max_duration_s. */
  bool publishTick(std::int64_t target_ns) {
    if (held_) {  // resume pacing from now: a hold must not be followed by a burst
      held_ = false;
      anchor_wall_ = ros::WallTime::now();
      anchor_ticks_ = ticks_;
    }
    clk_.clock.fromNSec(static_cast<std::uint64_t>(target_ns));
    pub_.publish(clk_);
    published_ns_ = target_ns;
    if (target_ns == gridTick(ticks_ + 1)) ++ticks_;  // a tick of the grid
    if (p_.max_duration_s > 0.0 && published_ns_ - start_ns_ >= max_ns_) {
      ROS_INFO_STREAM("sim_clock_node: reached max_duration_s = " << p_.max_duration_s);
      return false;
    }
    const ros::WallTime next =
        anchor_wall_ + ros::WallDuration(static_cast<double>(ticks_ - anchor_ticks_) * wall_period_);
    const ros::WallTime now = ros::WallTime::now();
    if (next > now) (next - now).sleep();
    return true;
  }

  void rateStatus(diagnostic_updater::DiagnosticStatusWrapper& st) {
    constexpr double kLagRatio = 0.8;  // below this fraction of the requested rate: falling behind
    const ros::WallTime w = ros::WallTime::now();
    const double dw = (w - diag_wall_).toSec();
    const double ds = (std::max<std::int64_t>(published_ns_, 0) - diag_sim_ns_) * 1e-9;
    const double achieved = dw > 0.0 ? ds / dw : 0.0;
    const double held_share =
        diag_loops_ > 0 ? static_cast<double>(diag_held_loops_) / static_cast<double>(diag_loops_) : 0.0;
    st.add("requested rate", p_.rate);
    st.add("achieved rate", achieved);
    st.add("sim time [s]", std::max<std::int64_t>(published_ns_, 0) * 1e-9);
    st.add("share of loops held by lockstep clients", held_share);
    if (published_ns_ < 0)
      st.summary(diagnostic_msgs::DiagnosticStatus::WARN, "not started (waiting for the recorder)");
    else if (held_share > 0.5)
      st.summary(diagnostic_msgs::DiagnosticStatus::OK, "held by lockstep clients most of the time");
    else if (achieved < kLagRatio * p_.rate)
      st.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "sim falling behind: %.2f of the requested %.2f x real time",
                  achieved, p_.rate);
    else
      st.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.2f x real time", achieved);
    diag_wall_ = w;
    diag_sim_ns_ = std::max<std::int64_t>(published_ns_, 0);
    diag_held_loops_ = diag_loops_ = 0;
  }

  const ClockParams p_;
  const std::int64_t step_ns_, start_ns_, first_tick_ns_, max_ns_;
  const double wall_period_;  ///< [s] wall time per tick
  std::map<std::string, Client> clients_;
  ros::Publisher pub_;
  ros::Subscriber hold_sub_;
  rosgraph_msgs::Clock clk_;
  ros::WallTime anchor_wall_, last_repeat_;
  long long ticks_ = 0, anchor_ticks_ = 0;
  std::int64_t published_ns_ = -1;
  bool held_ = false;
  diagnostic_updater::Updater diag_;
  std::int64_t diag_sim_ns_ = 0;
  ros::WallTime diag_wall_, diag_next_;
  long long diag_held_loops_ = 0, diag_loops_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();
  vehicle_sims::watchMaster();  // a restarted master: this node registers again
  ros::init(argc, argv, "sim_clock");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    const ClockParams p = readParams(pnh);
    SimClock clock(nh, p);
    if (!p.recorder.empty()) {
      std::vector<std::string> topics;
      std::istringstream is(p.hold_topics);
      for (std::string t; is >> t;) topics.push_back(ros::names::resolve(t));
      holdForRecorder(ros::names::resolve(p.recorder), topics, p.hold_timeout_s);
    }
    clock.run();
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("sim_clock_node: " << e.what());
    return 1;
  }
  return 0;
}
