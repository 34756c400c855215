// ROC search sensor node: emits mrobot_msgs/CellDetection looks on /search/detections.
#include "../src/ros/search_sensor.h"

#include <ros/ros.h>
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/master_watch.h>

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "search_sensor_node");
  ros::NodeHandle nh, pnh("~");
  try {
    world_sims::SearchSensorNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("search_sensor_node: " << e.what());
    ros::requestShutdown();
    return 1;
  }
  return 0;
}
