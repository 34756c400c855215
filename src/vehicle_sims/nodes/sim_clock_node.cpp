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
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <mrobot_msgs/ClockHold.h>
#include <ros/master.h>
#include <ros/ros.h>

#include "vehicle_sims/process_lifetime.h"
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
      unsubscribed.push_back("(master not reachable)");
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

}  // namespace

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();
  vehicle_sims::watchMaster();  // a restarted master: this node registers again
  ros::init(argc, argv, "sim_clock");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  double step_s = 0.01, rate = 1.0, max_duration_s = 0.0, start_s = 0.0, lockstep_timeout_s = 30.0, first_tick_s = 0.0;
  std::vector<std::string> lockstep_clients;
  std::string recorder, hold_topics;
  double hold_timeout_s = 30.0;
  pnh.param("hold_for_recorder", recorder, recorder);
  pnh.param("hold_for_topics", hold_topics, hold_topics);
  pnh.param("hold_timeout_s", hold_timeout_s, hold_timeout_s);
  pnh.param("step_s", step_s, step_s);
  pnh.param("rate", rate, rate);
  pnh.param("max_duration_s", max_duration_s, max_duration_s);
  pnh.param("start_s", start_s, start_s);
  pnh.param("first_tick_s", first_tick_s, step_s);
  pnh.param("lockstep_clients", lockstep_clients, lockstep_clients);
  pnh.param("lockstep_timeout_s", lockstep_timeout_s, lockstep_timeout_s);
  if (!std::isfinite(step_s) || step_s <= 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~step_s must be > 0 (got " << step_s << ")");
    return 1;
  }
  if (!std::isfinite(rate) || rate <= 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~rate must be > 0 (got " << rate << ")");
    return 1;
  }
  if (!std::isfinite(max_duration_s) || max_duration_s < 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~max_duration_s must be >= 0 (got " << max_duration_s << ")");
    return 1;
  }
  if (!std::isfinite(first_tick_s) || first_tick_s <= 0.0 || first_tick_s > step_s) {
    ROS_ERROR_STREAM("sim_clock_node: ~first_tick_s must be in (0, ~step_s = " << step_s << "] (got " << first_tick_s
                                                                               << ")");
    return 1;
  }
  if (!std::isfinite(start_s) || start_s < 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~start_s must be >= 0 (got " << start_s << ")");
    return 1;
  }
  if (!std::isfinite(hold_timeout_s) || hold_timeout_s < 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~hold_timeout_s must be >= 0 (got " << hold_timeout_s << ")");
    return 1;
  }
  if (!std::isfinite(lockstep_timeout_s) || lockstep_timeout_s < 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~lockstep_timeout_s must be >= 0 (got " << lockstep_timeout_s << ")");
    return 1;
  }
  std::map<std::string, Client> clients;
  for (const auto& c : lockstep_clients) {
    if (c.empty()) {
      ROS_ERROR_STREAM("sim_clock_node: ~lockstep_clients must not contain an empty name");
      return 1;
    }
    clients[c] = Client();
  }
  // Latched: a node that starts while the clock is held gets the held time on connecting.
  ros::Publisher pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
  if (!recorder.empty()) {
    std::vector<std::string> topics;
    std::istringstream is(hold_topics);
    for (std::string t; is >> t;) topics.push_back(ros::names::resolve(t));
    holdForRecorder(ros::names::resolve(recorder), topics, hold_timeout_s);
  }
  ros::Subscriber hold_sub;
  if (!clients.empty()) {
    hold_sub = nh.subscribe<mrobot_msgs::ClockHold>(
        "sim_clock/hold", 100,
        [&clients](const mrobot_msgs::ClockHold::ConstPtr& m) {
          auto it = clients.find(m->client);
          if (it == clients.end()) {
            ROS_WARN_STREAM_THROTTLE(5.0, "sim_clock_node: ignoring a hold from unknown client '" << m->client << "'");
            return;
          }
          if (it->second.dropped) ROS_WARN_STREAM("sim_clock_node: hold client '" << m->client << "' is back");
          it->second.until_ns = static_cast<std::int64_t>(m->until.toNSec());
          it->second.waiting = false;
          it->second.dropped = false;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());  // a hold per event: no Nagle delay
  }
  ROS_INFO_STREAM("sim_clock_node: step "
                  << step_s << " s, rate " << rate << "x real time"
                  << (clients.empty() ? "" : ", lockstep with " + std::to_string(clients.size()) + " hold client(s)"));

  const std::int64_t step_ns = std::llround(step_s * 1e9);
  const std::int64_t start_ns = std::llround(start_s * 1e9);
  const std::int64_t first_tick_ns = start_ns + std::llround(first_tick_s * 1e9);
  const std::int64_t max_ns = std::llround(max_duration_s * 1e9);
  const double wall_period = step_s / rate;
  ros::WallTime anchor_wall = ros::WallTime::now();
  long long ticks = 0, anchor_ticks = 0;
  std::int64_t published_ns = -1;
  bool held = false;
  ros::WallTime last_repeat;
  constexpr double kHoldRepeatS = 0.05;  // [s] wall time between repeats of a held time
  rosgraph_msgs::Clock clk;

  // Diagnostics (/diagnostics, once a wall second): the achieved rate of sim time against the
  // requested one. Held by a lockstep client, the clock is as fast as its slowest client.
  diagnostic_updater::Updater diag(nh);
  diag.setHardwareID("sim_clock");
  std::int64_t diag_sim_ns = 0;
  ros::WallTime diag_wall = ros::WallTime::now(), diag_next = diag_wall;
  long long diag_held_loops = 0, diag_loops = 0;
  const double lag_ratio = 0.8;  // below this fraction of the requested rate: falling behind
  diag.add("sim clock rate", [&](diagnostic_updater::DiagnosticStatusWrapper& st) {
    const ros::WallTime w = ros::WallTime::now();
    const double dw = (w - diag_wall).toSec();
    const double ds = (std::max<std::int64_t>(published_ns, 0) - diag_sim_ns) * 1e-9;
    const double achieved = dw > 0.0 ? ds / dw : 0.0;
    const double held_share =
        diag_loops > 0 ? static_cast<double>(diag_held_loops) / static_cast<double>(diag_loops) : 0.0;
    st.add("requested rate", rate);
    st.add("achieved rate", achieved);
    st.add("sim time [s]", std::max<std::int64_t>(published_ns, 0) * 1e-9);
    st.add("share of loops held by lockstep clients", held_share);
    if (published_ns < 0)
      st.summary(diagnostic_msgs::DiagnosticStatus::WARN, "not started (waiting for the recorder)");
    else if (held_share > 0.5)
      st.summary(diagnostic_msgs::DiagnosticStatus::OK, "held by lockstep clients most of the time");
    else if (achieved < lag_ratio * rate)
      st.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "sim falling behind: %.2f of the requested %.2f x real time",
                  achieved, rate);
    else
      st.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.2f x real time", achieved);
    diag_wall = w;
    diag_sim_ns = std::max<std::int64_t>(published_ns, 0);
    diag_held_loops = diag_loops = 0;
  });

  while (ros::ok()) {
    ros::spinOnce();
    ++diag_loops;
    if (held) ++diag_held_loops;
    if (ros::WallTime::now() >= diag_next) {
      diag_next += ros::WallDuration(1.0);
      diag.force_update();
    }
    const std::int64_t next_tick_ns =
        published_ns < 0 ? first_tick_ns : start_ns + static_cast<std::int64_t>(ticks + 1) * step_ns;  // never t = 0
    std::int64_t limit_ns = std::numeric_limits<std::int64_t>::max();
    const ros::WallTime wall_now = ros::WallTime::now();
    for (auto& [name, c] : clients) {
      if (c.dropped) continue;
      const std::int64_t u = c.until_ns < 0 ? first_tick_ns : c.until_ns;  // unheard: hold at the first tick
      if (published_ns >= 0 && u <= published_ns) {
        // Clients repeat their hold while the clock waits on them; silence means a dead client.
        if (!c.waiting) {
          c.waiting = true;
          c.waiting_since = wall_now;
        } else if (lockstep_timeout_s > 0.0 && (wall_now - c.waiting_since).toSec() > lockstep_timeout_s) {
          ROS_ERROR_STREAM("sim_clock_node: hold client '" << name << "' kept the clock at " << published_ns * 1e-9
                                                           << " s without a word for " << lockstep_timeout_s
                                                           << " s of wall time; going on without it");
          c.dropped = true;
          continue;
        }
      }
      limit_ns = std::min(limit_ns, u);
    }
    // The first tick is always published (nodes need a valid time to start and to speak).
    const std::int64_t target_ns = published_ns < 0 ? next_tick_ns : std::min(next_tick_ns, limit_ns);
    if (target_ns <= published_ns) {  // held by a client
      if (!held) {
        last_repeat = wall_now;
      } else if ((wall_now - last_repeat).toSec() >= kHoldRepeatS) {
        // Repeat the held time while a hold lasts: the simulators repeat their state for a
        // client still waiting for it. Not at once: most holds end within a millisecond, and
        // every repeat is a message to every node.
        pub.publish(clk);
        last_repeat = wall_now;
      }
      held = true;
      ros::WallDuration(0.0002).sleep();
      continue;
    }
    if (held) {  // resume pacing from now: a hold must not be followed by a burst
      held = false;
      anchor_wall = ros::WallTime::now();
      anchor_ticks = ticks;
    }
    clk.clock.fromNSec(static_cast<std::uint64_t>(target_ns));
    pub.publish(clk);
    published_ns = target_ns;
    if (target_ns == start_ns + static_cast<std::int64_t>(ticks + 1) * step_ns) ++ticks;  // a tick of the grid
    if (max_duration_s > 0.0 && published_ns - start_ns >= max_ns) {
      ROS_INFO_STREAM("sim_clock_node: reached max_duration_s = " << max_duration_s);
      break;
    }
    // Absolute schedule: no drift accumulates from sleep jitter.
    const ros::WallTime next = anchor_wall + ros::WallDuration(static_cast<double>(ticks - anchor_ticks) * wall_period);
    const ros::WallTime now = ros::WallTime::now();
    if (next > now) (next - now).sleep();
  }
  return 0;
}
