// One simulated vehicle (UUV / USV / UAV / target), configured from private parameters.
// Exits with status 1 and a ROS_ERROR naming the parameter if the configuration is invalid.
#include <stdexcept>

#include <ros/ros.h>

#include "vehicle_sims/process_lifetime.h"
#include "vehicle_sims/master_watch.h"

#include "ros/param_loader.h"
#include "ros/vehicle_sim_ros.h"

int main(int argc, char** argv) {
  vehicle_sims::dieWithParent();
  vehicle_sims::watchMaster();  // a restarted master: this node registers again
  ros::init(argc, argv, "vehicle_sim");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  XmlRpc::XmlRpcValue params;
  if (!ros::param::get(pnh.getNamespace(), params)) {
    ROS_ERROR_STREAM("vehicle_sim_node: invalid configuration in " << pnh.getNamespace()
                                                                   << ": parameters: missing key 'name' "
                                                                      "(no private parameters at all)");
    return 1;
  }
  std::unique_ptr<vehicle_sims::VehicleSimRos> sim;
  try {
    const vehicle_sims::NodeConfig cfg = vehicle_sims::parseNodeConfig(params);
    sim = std::make_unique<vehicle_sims::VehicleSimRos>(nh, cfg);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR_STREAM("vehicle_sim_node: invalid configuration in " << pnh.getNamespace() << ": " << e.what());
    return 1;
  }
  if (!ros::Time::isSimTime()) ROS_WARN("vehicle_sim_node: /use_sim_time is not set; stepping on wall time");
  ros::spin();
  return 0;
}
