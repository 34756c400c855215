// Batch configuration from the shipped YAML files (mrobot_batch: needs vehicle_sims' range
// channel, which the ROS-free mission core does not link).
#include <filesystem>
#include <stdexcept>

#include "mrobot/survey_config.h"

namespace mrobot {
BatchConfig loadBatchConfig(const std::string& dir, const std::string& target,
                            const std::vector<std::string>& overlays) {
  namespace fs = std::filesystem;
  if (target.empty() || target.find_first_of("/\\.") != std::string::npos)
    throw std::invalid_argument("target: bad name '" + target + "'");
  const std::string tfile = dir + "/target_" + target + ".yaml";
  if (!fs::is_regular_file(tfile)) throw std::invalid_argument("target '" + target + "': no file " + tfile);
  ParamSource p;
  const std::string mfile = dir + "/mission.yaml";
  if (!fs::is_regular_file(mfile)) throw std::invalid_argument("no mission file " + mfile);
  p.addFile(mfile);
  if (p.size() == 0) throw std::invalid_argument("mission file " + mfile + " is empty (no parameters)");
  p.addFile(tfile);
  for (const auto& o : overlays) {
    if (o.empty() || o.find_first_of("/\\.") != std::string::npos)
      throw std::invalid_argument("overlay: bad name '" + o + "'");
    const std::string f = dir + "/" + o + ".yaml";
    if (!fs::is_regular_file(f)) throw std::invalid_argument("overlay '" + o + "': no file " + f);
    p.addFile(f);
  }
  BatchConfig b;
  b.mission = loadSurveyMissionConfig(p);
  b.target = loadTargetModel(p);
  int seed = 1;
  p.get("seed", &seed);
  b.seed = static_cast<std::uint64_t>(seed);
  b.channel = loadRangeChannelConfig(p, b.mission);
  p.get("batch.max_time_s", &b.max_time_s);
  p.get("batch.dt_s", &b.dt_s);
  std::string env = b.mission.environment.bounded ? "tank" : "open_water";
  p.get("environment.vehicle_set", &env);  // <env>_{uav,usv,uuv}.yaml
  if (env.empty() || env.find_first_of("/\\.") != std::string::npos)
    throw std::invalid_argument("environment.vehicle_set: bad name '" + env + "'");
  for (const char* v : {"uav", "usv", "uuv"}) {
    ParamSource vp;
    vp.addFile(dir + "/" + env + "_" + v + ".yaml");
    BatchVehicle bv = loadBatchVehicle(vp, v);
    if (vp.size() == 0) throw std::invalid_argument("vehicle file " + dir + "/" + env + "_" + v + ".yaml is empty");
    if (std::string(v) == "uav")
      b.uav = bv;
    else if (std::string(v) == "usv")
      b.usv = bv;
    else
      b.uuv = bv;
  }
  b.validate();
  return b;
}

vehicle_sims::SurveyRangeChannelConfig loadRangeChannelConfig(const ParamSource& p, const SurveyMissionConfig& m) {
  return vehicle_sims::loadSurveyRangeChannelConfig(p, m.cna.acoustic_range_m);
}
}  // namespace mrobot
