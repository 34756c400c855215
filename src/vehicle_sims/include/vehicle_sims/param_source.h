#pragma once
/**
 * @file param_source.h
 * Read-only hierarchical parameters addressed by dotted keys ("cna.speed_mps"), so that one
 * loader serves the ROS parameter server (ros layer) and YAML files (batch tools).
 */
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace vehicle_sims {

class ParamSource {
 public:
  virtual ~ParamSource() = default;
  /** Each get() leaves *v untouched and returns false if `key` is absent; it throws
   *  std::invalid_argument naming the key if the value has the wrong type. */
  virtual bool get(const std::string& key, double* v) const = 0;
  virtual bool get(const std::string& key, int* v) const = 0;
  virtual bool get(const std::string& key, bool* v) const = 0;
  virtual bool get(const std::string& key, std::string* v) const = 0;
  virtual bool get(const std::string& key, std::vector<double>* v) const = 0;
  virtual bool has(const std::string& key) const = 0;
};

/** YAML files overlaid in order (later files override keys of earlier ones). */
class YamlParamSource : public ParamSource {
 public:
  /** @throws std::invalid_argument naming the file on a read/parse error. */
  void addFile(const std::string& path);
  /** Overlay a YAML document given as text. */
  void addString(const std::string& yaml, const std::string& name = "<string>");
  bool get(const std::string& key, double* v) const override;
  bool get(const std::string& key, int* v) const override;
  bool get(const std::string& key, bool* v) const override;
  bool get(const std::string& key, std::string* v) const override;
  bool get(const std::string& key, std::vector<double>* v) const override;
  bool has(const std::string& key) const override { return leaves_.count(key) > 0; }
  /** Number of keys read so far (0: every file was empty). */
  std::size_t size() const { return leaves_.size(); }

 private:
  void flatten(const YAML::Node& n, const std::string& prefix);
  std::map<std::string, YAML::Node> leaves_;
};

}  // namespace vehicle_sims
