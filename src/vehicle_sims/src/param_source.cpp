#include "vehicle_sims/param_source.h"

#include <stdexcept>

#include "vehicle_sims/yaml_file.h"

namespace vehicle_sims {

void YamlParamSource::addFile(const std::string& path) {
  const YAML::Node root = vehicle_sims::loadYamlFile(path, "config file");
  try {
    flatten(root, "");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("config file '" + path + "': " + e.what());
  }
}

void YamlParamSource::addString(const std::string& yaml, const std::string& name) {
  try {
    flatten(YAML::Load(yaml), "");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("config '" + name + "': " + e.what());
  }
}

void YamlParamSource::flatten(const YAML::Node& n, const std::string& prefix) {
  if (n.IsMap()) {
    for (const auto& kv : n)
      flatten(kv.second, prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>());
  } else if (!prefix.empty()) {
    leaves_[prefix] = n;
  }
}

namespace {
template <typename T>
bool scalar(const std::map<std::string, YAML::Node>& m, const std::string& key, T* v, const char* type) {
  const auto it = m.find(key);
  if (it == m.end()) return false;
  try {
    if (!it->second.IsScalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    *v = it->second.as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("parameter " + key + " must be a " + type);
  }
  return true;
}
}  // namespace

bool YamlParamSource::get(const std::string& k, double* v) const { return scalar(leaves_, k, v, "number"); }
bool YamlParamSource::get(const std::string& k, int* v) const { return scalar(leaves_, k, v, "integer"); }
bool YamlParamSource::get(const std::string& k, bool* v) const { return scalar(leaves_, k, v, "boolean"); }
bool YamlParamSource::get(const std::string& k, std::string* v) const { return scalar(leaves_, k, v, "string"); }

bool YamlParamSource::get(const std::string& key, std::vector<double>* v) const {
  const auto it = leaves_.find(key);
  if (it == leaves_.end()) return false;
  try {
    if (!it->second.IsSequence()) throw YAML::Exception(YAML::Mark(), "not a list");
    *v = it->second.as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument("parameter " + key + " must be a list of numbers");
  }
  return true;
}

}  // namespace vehicle_sims
