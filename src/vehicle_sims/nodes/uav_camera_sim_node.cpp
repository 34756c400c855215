// uav_camera_sim_node: simulated nadir camera of the UAV (renders the floating target).
// Exits 1 with a ROS_ERROR naming the parameter on a bad configuration.
#include <ros/ros.h>

#include "ros/uav_camera_sim.h"
#include <vehicle_sims/process_lifetime.h>
#include <vehicle_sims/master_watch.h>

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();  // roslaunch killed (even -9): this node shuts down too
  vehicle_sims::watchMaster();    // a restarted master: this node registers again
  ros::init(argc, argv, "uav_camera_sim");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::unique_ptr<vehicle_sims::UavCameraSim> sim;
  try {
    sim = std::make_unique<vehicle_sims::UavCameraSim>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("uav_camera_sim_node: invalid configuration: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
