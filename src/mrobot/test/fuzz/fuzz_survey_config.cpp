// libFuzzer harness: survey mission and batch vehicle configs (ParamSource +
// loadSurveyMissionConfig / loadTargetModel / loadCameraModel / loadBatchVehicle, the
// loaders of config/survey/*.yaml used by survey_study and, through the parameter tree as YAML, by
// mrobot_node). Each loader either returns a configuration that is valid (validate() passes;
// a batch vehicle has a finite start and finite, positive speed and turn rate) or throws
// std::invalid_argument naming the parameter.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "mrobot/survey_config.h"

namespace {
template <class F>
void loadOrReject(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mrobot::ParamSource p;
  try {
    p.addString(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  loadOrReject([&] { mrobot::loadSurveyMissionConfig(p).validate(); });
  loadOrReject([&] { mrobot::loadTargetModel(p).validate(); });
  loadOrReject([&] { mrobot::loadCameraModel(p).validate(); });
  for (const char* type : {"uav", "usv", "uuv"}) {
    mrobot::BatchVehicle v;
    try {
      v = mrobot::loadBatchVehicle(p, type);
    } catch (const std::invalid_argument&) {
      continue;
    }
    if (!v.start.allFinite() || !std::isfinite(v.yaw_rad) || !(v.cruise_speed_mps > 0.0) ||
        !std::isfinite(v.cruise_speed_mps) || !(v.max_turn_rate_rad_s > 0.0) || !std::isfinite(v.max_turn_rate_rad_s) ||
        !(v.drift_fraction >= 0.0) || !std::isfinite(v.drift_fraction) || !(v.direction_walk >= 0.0) ||
        !std::isfinite(v.direction_walk))
      std::abort();  // an invalid vehicle was accepted (the batch run would fail later)
  }
  return 0;
}
