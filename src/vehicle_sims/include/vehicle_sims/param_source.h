#pragma once
/**
 * @file param_source.h
 * The one way every package reads its configuration: YAML, through one typed key reader.
 *
 * - `readKey` / `requireKey` read one key of a YAML map, `checkKeys` rejects unknown keys,
 *   `valueAs` converts one value; they serve the loaders that walk a document section by
 *   section (search, tracking, the planner section).
 * - `ParamSource` overlays whole YAML documents (later ones override keys of earlier ones) and
 *   addresses their leaves by dotted keys ("cna.speed_mps"): the survey, the vehicle models.
 * - The ROS layer (vehicle_sims/ros/param_tree.h) turns a node's parameter tree into the same
 *   YAML once and hands it to the same loaders.
 *
 * Every error is one std::invalid_argument in one style, naming the file or section and the
 * key: "<where>.<key>: expected <kind>, got <value>" (e.g. "config/survey/mission.yaml:
 * cna.speed_mps: expected a finite number, got 'fast' (line 40, column 14)"), "<where>: unknown key 'k'",
 * "<where>: missing key 'k'".
 */
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace vehicle_sims {

/** Throws std::invalid_argument("<where>: <what>"). */
[[noreturn]] void configError(const std::string& where, const std::string& what);

/** "<where>.<key>"; "<where> <key>" when `where` ends in ':' (a file: "env file a.yaml:");
 *  `key` alone when `where` is empty. */
std::string keyPath(const std::string& where, const std::string& key);

/** A YAML value as an error message shows it: 'text', a list, a map, nothing; with its place
 *  in the file (" (line 3, column 5)") when it was read from one. */
std::string describeYaml(const YAML::Node& n);

template <typename T>
struct IsList : std::false_type {};
template <typename U>
struct IsList<std::vector<U>> : std::true_type {};

/** What a value of type T must be, for the error text ("a finite number", "an integer", ...). */
template <typename T>
const char* kindOf() {
  if constexpr (std::is_same_v<T, bool>) {
    return "a boolean";
  } else if constexpr (std::is_integral_v<T>) {
    return "an integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "a finite number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "a string";
  } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
    return "a list of strings";
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    return "a list of integers";
  } else {
    static_assert(std::is_same_v<T, std::vector<double>>, "a config value is a scalar or a list of them");
    return "a list of finite numbers";
  }
}

/**
 * `n` as T (bool, an integer type, double, std::string, or a std::vector of double, int or
 * std::string); a number must be finite (NaN and inf are refused).
 * @throws std::invalid_argument "<where>: expected <kind>, got <n>"
 */
template <typename T>
T valueAs(const YAML::Node& n, const std::string& where) {
  T v{};
  if constexpr (IsList<T>::value) {  // a list: each element checked, a bad one named by its index
    if (!n.IsSequence()) configError(where, std::string("expected ") + kindOf<T>() + ", got " + describeYaml(n));
    for (std::size_t i = 0; i < n.size(); ++i)
      v.push_back(valueAs<typename T::value_type>(n[i], where + "[" + std::to_string(i) + "]"));
  } else {
    bool ok = n.IsScalar();
    if (ok) {
      try {
        v = n.as<T>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(v);
    if (!ok) configError(where, std::string("expected ") + kindOf<T>() + ", got " + describeYaml(n));
  }
  return v;
}

/**
 * Reads `map[key]` into `out` when the key is present (true); an absent key (or an absent or
 * null `map`) leaves `out` untouched (false).
 * @throws std::invalid_argument "<where>: expected a map, ..." when `map` is another value, or
 *         valueAs' error at "<where>.<key>"
 */
template <typename T>
bool readKey(const YAML::Node& map, const std::string& key, T& out, const std::string& where) {
  if (!map || map.IsNull()) return false;
  if (!map.IsMap()) configError(where, "expected a map, got " + describeYaml(map));
  const YAML::Node n = map[key];
  if (!n) return false;
  out = valueAs<T>(n, keyPath(where, key));
  return true;
}

/** As readKey, but an absent key is an error "<where>: missing key '<key>'". */
template <typename T>
void requireKey(const YAML::Node& map, const std::string& key, T& out, const std::string& where) {
  if (!readKey(map, key, out, where)) configError(where, "missing key '" + key + "'");
}

/**
 * Every key of `map` is one of `allowed` (an absent `map` passes).
 * @throws std::invalid_argument "<where>: unknown key '<k>'", or "<where>: expected a map, ..."
 */
void checkKeys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed);

/** YAML documents overlaid in order (later documents override keys of earlier ones), their
 *  leaves addressed by dotted keys; each leaf remembers the document it came from, which
 *  its errors name. */
class ParamSource {
 public:
  /** @throws std::invalid_argument naming the file on a read/parse error. */
  void addFile(const std::string& path);
  /** Overlay a YAML document given as text; `name` stands for its file in errors. */
  void addString(const std::string& yaml, const std::string& name = "<string>");
  /** Overlay a parsed YAML document (a map; any other value adds nothing). */
  void addNode(const YAML::Node& root, const std::string& name);

  /** Reads `key` into *v when present (true); absent: *v untouched (false).
   *  @throws std::invalid_argument "<document>: <key>: expected <kind>, got <value>" */
  template <typename T>
  bool get(const std::string& key, T* v) const {
    const auto it = leaves_.find(key);
    if (it == leaves_.end()) return false;
    *v = valueAs<T>(it->second.value, it->second.document + ": " + key);
    return true;
  }
  bool has(const std::string& key) const { return leaves_.count(key) > 0; }
  /** The value at `key` (an undefined node when absent), for a composite value a loader walks
   *  with valueAs (e.g. a list of [x, y]). */
  YAML::Node node(const std::string& key) const {
    const auto it = leaves_.find(key);
    return it == leaves_.end() ? YAML::Node(YAML::NodeType::Undefined) : it->second.value;
  }
  /** "<document>: <key>" for a loader's own checks of a value read (just `key` when absent). */
  std::string where(const std::string& key) const {
    const auto it = leaves_.find(key);
    return it == leaves_.end() ? key : it->second.document + ": " + key;
  }
  /** Number of keys read so far (0: every document was empty). */
  std::size_t size() const { return leaves_.size(); }

 private:
  struct Leaf {
    YAML::Node value;
    std::string document;
  };
  void flatten(const YAML::Node& n, const std::string& prefix, const std::string& document);
  std::map<std::string, Leaf> leaves_;
};

}  // namespace vehicle_sims
