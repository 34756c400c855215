#include <stdexcept>

#include "tracking_planner/multi_qlearning_policy.h"
#include "tracking_planner/policy.h"
#include "tracking_planner/trial_config.h"

namespace tracking_planner {

std::shared_ptr<UuvMotionPolicy> makePolicy(const std::string& name, const TrackingMissionConfig& config) {
  if (name == "stationary") return std::make_shared<StationaryPolicy>();
  if (name == "qlearning") return makeMultiQLearningPolicy(config);  // Algorithm 3
  throw std::invalid_argument("unknown policy '" + name + "' (expected stationary | qlearning)");
}

}  // namespace tracking_planner
