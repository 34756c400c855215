// camera_seabed_sim_node: simulated downward UUV camera of the search mission's `camera`
// sensor mode (src/ros/camera_seabed_sim.h).
#include <memory>

#include <ros/ros.h>

#include "../src/ros/camera_seabed_sim.h"
#include <vehicle_sims/master_watch.h>
#include <vehicle_sims/process_lifetime.h>

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "camera_seabed_sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<world_sims::CameraSeabedSim> node;
  try {
    node = std::make_unique<world_sims::CameraSeabedSim>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("camera_seabed_sim_node: bad configuration: " << e.what());
    ros::requestShutdown();
    return 1;
  }
  ros::spin();
  return 0;
}
