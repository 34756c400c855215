#pragma once
/**
 * @file param_tree.h
 * The ROS side of the one parameter-source pattern (vehicle_sims/param_source.h): a node's
 * parameter tree becomes YAML once and goes to the same loaders as the YAML files, so a
 * parameter is read, type-checked and reported in one way in ROS and in batch. The other way,
 * a config struct's YAML dump becomes a parameter subtree (`rosparam get /mrobot/search`
 * shows the effective configuration).
 */
#include <string>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include "vehicle_sims/param_source.h"

namespace vehicle_sims {

/** A parameter-server value as YAML: struct -> map, array -> sequence, scalars as themselves. */
YAML::Node toYaml(const XmlRpc::XmlRpcValue& v);

/**
 * YAML as a parameter-server value: map -> struct, sequence -> array; a quoted scalar is a
 * string; a plain scalar is a bool (true/false), an int or a double when it reads wholly as
 * one, else a string.
 * @throws std::invalid_argument on a map key that is not a scalar
 */
XmlRpc::XmlRpcValue toXmlRpc(const YAML::Node& n);

/**
 * Replaces the subtree `key` of `nh` (e.g. "~search") with the YAML document `yaml_text`
 * (the effective configuration, after the YAML defaults and every override).
 */
void setParamTree(const ros::NodeHandle& nh, const std::string& key, const std::string& yaml_text);

/**
 * The subtree `key` of `nh` as YAML text, or "" when it is not set.
 * @throws std::invalid_argument naming the parameter when it is not a map
 */
std::string getParamTree(const ros::NodeHandle& nh, const std::string& key);

/**
 * The subtree `key` of `nh` (default: the node handle's own namespace, e.g. a node's private
 * parameters) as a ParamSource whose errors name the namespace ("/mrobot: cna.speed_mps:
 * expected a finite number, got 'fast'"); empty when the subtree is not set.
 * @throws std::invalid_argument naming the parameter when it is not a map
 */
ParamSource paramSource(const ros::NodeHandle& nh, const std::string& key = "");

}  // namespace vehicle_sims
