// Simulated acoustic channel: TWTT ranging of the target by the UUVs/LBL beacons and delivery
// of each report to the lead over the modem link. See src/ros/acoustic_channel_node.h.
#include <ros/ros.h>

#include "../src/ros/acoustic_channel_node.h"
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/master_watch.h>

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "acoustic_channel_node");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<world_sims::AcousticChannelNode> node;
  try {
    node = std::make_unique<world_sims::AcousticChannelNode>(nh, pnh, world_sims::loadChannelNodeConfig(pnh));
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("acoustic_channel_node: bad configuration: " << e.what());
    ros::requestShutdown();
    return 1;
  }
  ros::spin();
  return 0;
}
