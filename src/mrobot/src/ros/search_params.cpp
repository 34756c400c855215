#include "mrobot/ros/search_params.h"

#include "vehicle_sims/ros/param_tree.h"

#include <cmath>
#include <stdexcept>

namespace mrobot {

SearchParams loadSearchParams(const ros::NodeHandle& pnh) {
  SearchParams p;
  std::string file;
  if (pnh.getParam("config", file) && !file.empty()) {
    p.config = search_planner::loadMissionConfig(file, p.config);
  }
  if (pnh.getParam("overlay", file) && !file.empty()) {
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
  pnh.getParam("env", p.config.env);
  pnh.getParam("planner", p.config.planner);
  int seed = 1;
  if (pnh.getParam("seed", seed)) {
    if (seed < 0) throw std::invalid_argument(pnh.resolveName("seed") + " must be >= 0, got " + std::to_string(seed));
  }
  p.seed = static_cast<std::uint64_t>(seed);
  pnh.getParam("reward_gain", p.config.qlearning.reward_gain);
  pnh.getParam("gamma", p.config.qlearning.gamma);
  pnh.getParam("vehicle", p.vehicle);
  pnh.getParam("depth_m", p.depth_m);
  pnh.getParam("acceptance_radius_m", p.acceptance_radius_m);
  if (p.vehicle.empty()) throw std::invalid_argument(pnh.resolveName("vehicle") + " must not be empty");
  if (!std::isfinite(p.depth_m) || p.depth_m < 0.0)
    throw std::invalid_argument(pnh.resolveName("depth_m") + " must be a finite depth >= 0 m");
  if (!std::isfinite(p.acceptance_radius_m) || p.acceptance_radius_m <= 0.0 ||
      p.acceptance_radius_m >= 0.5 * p.config.grid.cell_size_m)
    throw std::invalid_argument(pnh.resolveName("acceptance_radius_m") + " must be in (0, cell_size_m / 2)");
  search_planner::validate(p.config);
  return p;
}

void publishSearchParams(const ros::NodeHandle& pnh, const SearchParams& p) {
  vehicle_sims::setParamTree(pnh, "search", search_planner::dumpMissionConfig(p.config));
}

}  // namespace mrobot
