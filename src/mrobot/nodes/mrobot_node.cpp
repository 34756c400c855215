// mrobot_node: the mission planner hosted on the USV. ~mission ("survey" | "search" |
// "tracking") selects the mission; an unknown mission is reported and the node exits 1.
// ~autostart (default true) false: the mission waits for a ~mission_control goal.
#include <ros/ros.h>

#include "mrobot/ros/mission_control.h"
#include "mrobot/ros/mission_diagnostics.h"
#include "mrobot/ros/mission_ros.h"
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/master_watch.h>

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "mrobot");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string mission;
  if (!pnh.getParam("mission", mission)) {
    ROS_ERROR_STREAM("mrobot_node: required parameter " << pnh.resolveName("mission")
                                                        << " is missing (survey | search | tracking)");
    return 1;
  }
  std::unique_ptr<mrobot::MissionRos> m;
  try {
    m = mrobot::makeMission(mission, nh, pnh);
  } catch (const std::invalid_argument& e) {  // a mistyped parameter the mission reads before its config
    ROS_ERROR_STREAM("mrobot_node: " << e.what());
    return 1;
  }
  if (!m) {
    ROS_ERROR_STREAM("mrobot_node: unknown mission '" << mission << "' (~mission: survey | search | tracking)");
    return 1;
  }
  // start / pause / resume / abort (~mission_control, ~pause, ~resume, ~abort) and /diagnostics
  mrobot::MissionControl control(pnh, *m);
  std::unique_ptr<mrobot::MissionDiagnostics> diagnostics;
  try {
    const mrobot::MissionRos* mission = m.get();
    diagnostics = std::make_unique<mrobot::MissionDiagnostics>(nh, pnh, m->name(), m->vehicles(), m->linkTopic(),
                                                               [mission] { return mission->ended(); });
  } catch (const std::invalid_argument& e) {
    ROS_ERROR_STREAM("mrobot_node: " << e.what());
    return 1;
  }
  ROS_INFO_STREAM("mrobot_node: running the " << m->name() << " mission");
  ros::spin();
  return 0;
}
