#include "mrobot/ros/search_params.h"

#include "vehicle_sims/ros/param_tree.h"

#include <cmath>
#include <stdexcept>

namespace mrobot {

SearchParams loadSearchParams(const ros::NodeHandle& pnh) {
  SearchParams p;
  const vehicle_sims::ParamSource s = vehicle_sims::paramSource(pnh);
  std::string file;
  if (s.get("config", &file) && !file.empty()) {
    p.config = search_planner::loadMissionConfig(file, p.config);
  }
  file.clear();
  if (s.get("overlay", &file) && !file.empty()) {
    p.config = search_planner::loadMissionConfig(file, p.config);
  }
  const std::string server = vehicle_sims::getParamTree(pnh, "search");
  if (!server.empty()) {
    try {
      p.config = search_planner::parseMissionConfig(server, p.config);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(pnh.resolveName("search") + ": " + e.what());
    }
  }
  s.get("env", &p.config.env);
  s.get("planner", &p.config.planner);
  int seed = 1;
  s.get("seed", &seed);
  if (seed < 0) vehicle_sims::configError(s.where("seed"), "must be >= 0, got " + std::to_string(seed));
  p.seed = static_cast<std::uint64_t>(seed);
  s.get("reward_gain", &p.config.qlearning.reward_gain);
  s.get("gamma", &p.config.qlearning.gamma);
  s.get("vehicle", &p.vehicle);
  s.get("depth_m", &p.depth_m);
  s.get("acceptance_radius_m", &p.acceptance_radius_m);
  if (p.vehicle.empty()) vehicle_sims::configError(s.where("vehicle"), "must not be empty");
  if (p.depth_m < 0.0) vehicle_sims::configError(s.where("depth_m"), "must be a finite depth >= 0 m");
  if (p.acceptance_radius_m <= 0.0 || p.acceptance_radius_m >= 0.5 * p.config.grid.cell_size_m)
    vehicle_sims::configError(s.where("acceptance_radius_m"), "must be in (0, cell_size_m / 2)");
  search_planner::validate(p.config);
  return p;
}

void publishSearchParams(const ros::NodeHandle& pnh, const SearchParams& p) {
  vehicle_sims::setParamTree(pnh, "search", search_planner::dumpMissionConfig(p.config));
}

}  // namespace mrobot
