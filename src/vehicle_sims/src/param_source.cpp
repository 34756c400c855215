#include "vehicle_sims/param_source.h"

#include <stdexcept>

#include "vehicle_sims/yaml_file.h"

namespace vehicle_sims {

void configError(const std::string& where, const std::string& what) {
  if (where.empty()) throw std::invalid_argument(what);
  throw std::invalid_argument(where.back() == ':' ? where + " " + what : where + ": " + what);
}

std::string keyPath(const std::string& where, const std::string& key) {
  if (where.empty()) return key;
  return where.back() == ':' ? where + " " + key : where + "." + key;
}

namespace {
std::string what(const YAML::Node& n) {
  if (!n || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  constexpr std::size_t kMaxShown = 40;
  const std::string& s = n.Scalar();
  return "'" + (s.size() > kMaxShown ? s.substr(0, kMaxShown) + "..." : s) + "'";
}
}  // namespace

std::string describeYaml(const YAML::Node& n) {
  if (!n) return what(n);
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return what(n);
  return what(n) + " (line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1) + ")";
}

void checkKeys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) {
  if (!map) return;
  if (!map.IsMap()) configError(where, "expected a map, got " + describeYaml(map));
  for (const auto& kv : map) {
    const std::string k = valueAs<std::string>(kv.first, where + " (a key)");
    if (!allowed.count(k)) configError(where, "unknown key '" + k + "'");
  }
}

void ParamSource::addFile(const std::string& path) { addNode(loadYamlFile(path, "config file"), path); }

void ParamSource::addString(const std::string& yaml, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    configError(name, std::string("malformed YAML: ") + e.what());
  }
  addNode(root, name);
}

void ParamSource::addNode(const YAML::Node& root, const std::string& name) { flatten(root, "", name); }

void ParamSource::flatten(const YAML::Node& n, const std::string& prefix, const std::string& document) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k =
          valueAs<std::string>(kv.first, document + ": " + (prefix.empty() ? "a key" : prefix + " (a key)"));
      flatten(kv.second, prefix.empty() ? k : prefix + "." + k, document);
    }
  } else if (!prefix.empty()) {
    leaves_.erase(prefix);  // a later document overrides (erase + emplace: no Leaf assignment, which may throw)
    leaves_.emplace(prefix, Leaf{n, document});
  }
}

}  // namespace vehicle_sims
