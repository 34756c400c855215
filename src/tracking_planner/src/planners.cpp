#include "tracking_planner/planners.h"

#include <stdexcept>

#include "tracking_planner/collaborative_qlearning_planner.h"
#include "tracking_planner/trial_config.h"

namespace tracking_planner {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"stationary", "qlearning"};
  return names;
}

std::shared_ptr<TrackingPlanner> makePlanner(const std::string& name, const TrackingMissionConfig& config) {
  if (name == "stationary") return std::make_shared<StationaryPlanner>();
  if (name == "qlearning")  // Algorithm 3
    return std::make_shared<CollaborativeQLearningPlanner>(plannerConfigForMission(config));
  throw std::invalid_argument("unknown planner '" + name + "' (expected stationary | qlearning)");
}

}  // namespace tracking_planner
