#pragma once
/** @file ros_param_source.h  ParamSource over a ROS parameter namespace ("a.b" -> "a/b"). */
#include <ros/ros.h>

#include "vehicle_sims/param_source.h"

namespace vehicle_sims {

class RosParamSource : public ParamSource {
 public:
  explicit RosParamSource(const ros::NodeHandle& nh) : nh_(nh) {}
  bool get(const std::string& key, double* v) const override;
  bool get(const std::string& key, int* v) const override;
  bool get(const std::string& key, bool* v) const override;
  bool get(const std::string& key, std::string* v) const override;
  bool get(const std::string& key, std::vector<double>* v) const override;
  bool has(const std::string& key) const override;

 private:
  ros::NodeHandle nh_;
};

}  // namespace vehicle_sims
