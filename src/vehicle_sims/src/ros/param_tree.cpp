#include "vehicle_sims/ros/param_tree.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace vehicle_sims {

YAML::Node toYaml(const XmlRpc::XmlRpcValue& v) {
  XmlRpc::XmlRpcValue& m = const_cast<XmlRpc::XmlRpcValue&>(v);  // XmlRpcValue's accessors are not const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(m));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(static_cast<int>(m));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(static_cast<double>(m));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(m));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < m.size(); ++i) seq.push_back(toYaml(m[i]));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = m.begin(); it != m.end(); ++it) map[it->first] = toYaml(it->second);
      return map;
    }
    default:
      return YAML::Node();  // invalid, date/time, base64: nothing a config holds
  }
}

XmlRpc::XmlRpcValue toXmlRpc(const YAML::Node& n) {
  XmlRpc::XmlRpcValue out;
  if (n.IsMap()) {
    out = XmlRpc::XmlRpcValue();
    bool any = false;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) throw std::invalid_argument("parameter tree: a map key is not a scalar");
      out[kv.first.Scalar()] = toXmlRpc(kv.second);
      any = true;
    }
    if (!any) out.begin();  // an empty map stays a struct
    return out;
  }
  if (n.IsSequence()) {
    out.setSize(static_cast<int>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) out[static_cast<int>(i)] = toXmlRpc(n[i]);
    return out;
  }
  if (!n.IsScalar()) return XmlRpc::XmlRpcValue(std::string());
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return XmlRpc::XmlRpcValue(s);  // quoted: a string whatever it reads as
  if (s == "true") return XmlRpc::XmlRpcValue(true);
  if (s == "false") return XmlRpc::XmlRpcValue(false);
  const char* b = s.data();
  const char* e = s.data() + s.size();
  int i = 0;
  if (!s.empty() && std::from_chars(b, e, i).ptr == e) return XmlRpc::XmlRpcValue(i);
  double d = 0.0;
  if (!s.empty() && std::from_chars(b, e, d).ptr == e && std::isfinite(d)) return XmlRpc::XmlRpcValue(d);
  if (s == ".inf" || s == "-.inf") return XmlRpc::XmlRpcValue(s[0] == '-' ? -HUGE_VAL : HUGE_VAL);
  return XmlRpc::XmlRpcValue(s);
}

void setParamTree(const ros::NodeHandle& nh, const std::string& key, const std::string& yaml_text) {
  nh.deleteParam(key);  // no key of an earlier run survives beside the new ones
  nh.setParam(key, toXmlRpc(YAML::Load(yaml_text)));
}

std::string getParamTree(const ros::NodeHandle& nh, const std::string& key) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(key, v)) return "";
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw std::invalid_argument(nh.resolveName(key) + ": expected a map of config keys");
  YAML::Emitter em;
  em << toYaml(v);
  return em.c_str();
}

ParamSource paramSource(const ros::NodeHandle& nh, const std::string& key) {
  ParamSource p;
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(key, v)) return p;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw std::invalid_argument(nh.resolveName(key) + ": expected a map of config keys");
  p.addNode(toYaml(v), nh.resolveName(key));
  return p;
}

}  // namespace vehicle_sims
