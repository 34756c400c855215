#include <algorithm>
#include <stdexcept>

#include <xmlrpcpp/XmlRpcValue.h>

#include "vehicle_sims/ros/ros_param_source.h"

namespace vehicle_sims {

namespace {
std::string rosKey(std::string k) {
  std::replace(k.begin(), k.end(), '.', '/');
  return k;
}
bool fetch(const ros::NodeHandle& nh, const std::string& key, XmlRpc::XmlRpcValue* v) {
  return nh.hasParam(rosKey(key)) && nh.getParam(rosKey(key), *v);
}
[[noreturn]] void wrongType(const ros::NodeHandle& nh, const std::string& key, const char* type) {
  throw std::invalid_argument("parameter " + nh.resolveName(rosKey(key)) + " must be a " + type);
}
}  // namespace

bool RosParamSource::has(const std::string& key) const { return nh_.hasParam(rosKey(key)); }

bool RosParamSource::get(const std::string& key, double* v) const {
  XmlRpc::XmlRpcValue x;
  if (!fetch(nh_, key, &x)) return false;
  if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    *v = static_cast<double>(x);
  else if (x.getType() == XmlRpc::XmlRpcValue::TypeInt)
    *v = static_cast<int>(x);
  else
    wrongType(nh_, key, "number");
  return true;
}

bool RosParamSource::get(const std::string& key, int* v) const {
  XmlRpc::XmlRpcValue x;
  if (!fetch(nh_, key, &x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeInt) wrongType(nh_, key, "integer");
  *v = static_cast<int>(x);
  return true;
}

bool RosParamSource::get(const std::string& key, bool* v) const {
  XmlRpc::XmlRpcValue x;
  if (!fetch(nh_, key, &x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeBoolean) wrongType(nh_, key, "boolean");
  *v = static_cast<bool>(x);
  return true;
}

bool RosParamSource::get(const std::string& key, std::string* v) const {
  XmlRpc::XmlRpcValue x;
  if (!fetch(nh_, key, &x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeString) wrongType(nh_, key, "string");
  *v = static_cast<std::string>(x);
  return true;
}

bool RosParamSource::get(const std::string& key, std::vector<double>* v) const {
  XmlRpc::XmlRpcValue x;
  if (!fetch(nh_, key, &x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeArray) wrongType(nh_, key, "list of numbers");
  std::vector<double> out;
  for (int i = 0; i < x.size(); ++i) {
    if (x[i].getType() == XmlRpc::XmlRpcValue::TypeDouble)
      out.push_back(static_cast<double>(x[i]));
    else if (x[i].getType() == XmlRpc::XmlRpcValue::TypeInt)
      out.push_back(static_cast<int>(x[i]));
    else
      wrongType(nh_, key, "list of numbers");
  }
  *v = out;
  return true;
}

}  // namespace vehicle_sims
