#pragma once
/** @file survey_config.h  Survey mission configuration from parameters (ROS or YAML). */
#include "mrobot/world_model.h"
#include "mrobot/survey_batch.h"
#include "mrobot/survey_mission.h"

namespace mrobot {

/**
 * Mission config: starts from the struct defaults and overlays the keys found
 * (see config/survey/mission.yaml for the full list), then validates.
 * @throws std::invalid_argument naming the bad/mistyped parameter.
 */
SurveyMissionConfig loadSurveyMissionConfig(const ParamSource& p);
/**
 * One vehicle's batch settings from a vehicle_sims node config (`initial_pose.*`,
 * `<type>.cruise_speed_mps`, `<type>.max_turn_rate_rad_s`, `uuv.dead_reckoning.*`).
 */
BatchVehicle loadBatchVehicle(const ParamSource& p, const std::string& type);

}  // namespace mrobot

namespace mrobot {
/**
 * Batch configuration from the shipped YAML files: <dir>/mission.yaml overlaid by
 * <dir>/target_<target>.yaml (mission + ground truth), and <dir>/<env>_{uav,usv,uuv}.yaml
 * (vehicle starts and limits), env = "tank" if environment.bounded else "open_water".
 * @throws std::invalid_argument naming the file or parameter.
 */
/** Like loadBatchConfig(dir, target) with extra <dir>/<overlay>.yaml files laid over in order. */
BatchConfig loadBatchConfig(const std::string& config_dir, const std::string& target,
                            const std::vector<std::string>& overlays = {});
/**
 * The CNA range channel (`range_channel.*`; acoustic_range_m defaults to cna.acoustic_range_m,
 * range_sigma_m to the top-level range_sigma_m). Same keys in the batch and in
 * survey_range_channel_node. @throws std::invalid_argument naming the bad field.
 */
vehicle_sims::SurveyRangeChannelConfig loadRangeChannelConfig(const ParamSource& p, const SurveyMissionConfig& m);
}  // namespace mrobot
