#pragma once
/**
 * @file survey_batch.h
 * Lockstep, ROS-free harness of the survey mission: the same SurveyMission engine, the
 * vehicle_sims kinematic models (UAV, USV, UUV with dead reckoning), the simulated nadir
 * camera + OpenCV footprint extraction and the CNA ranging, stepped together in sim time.
 * Used by the survey_study CLI and the mission gtests.
 */
#include <cstdint>
#include <string>
#include <vector>

#include "mrobot/survey_mission.h"
#include "mrobot/world_model.h"
#include "vehicle_sims/target_renderer.h"
#include <vehicle_sims/survey_range_channel.h>

namespace mrobot {

/** Vehicle start poses and limits for the batch run (mirrors config/survey/<vehicle>.yaml). */
struct BatchVehicle {
  Vec3 start{0.0, 0.0, 0.0};  ///< [m]
  double yaw_rad = 0.0;
  double cruise_speed_mps = 0.5;
  double max_turn_rate_rad_s = 0.5;
  double drift_fraction = 0.03;  ///< UUV dead reckoning: error per metre travelled
  double direction_walk = 0.01;  ///< UUV DR direction random walk [rad/sqrt(m)]
};

struct BatchConfig {
  SurveyMissionConfig mission;
  TargetModel target;  ///< ground truth rendered by the camera
  vehicle_sims::RenderConfig render;
  BatchVehicle uav, usv, uuv;
  double dt_s = 0.1;             ///< [s] lockstep period (vehicle step and mission step)
  double camera_period_s = 0.5;  ///< [s] image period
  double max_time_s = 3600.0;    ///< [s] give up after this (mission not complete)
  std::uint64_t seed = 1;
  vehicle_sims::SurveyRangeChannelConfig channel;  ///< CNA ranging as the world delivers it
  double series_period_s = 10.0;                   ///< [s] UUV error time series sampling
  /** @throws std::invalid_argument naming the bad field (NaN pose, speed <= 0, ...). */
  void validate() const;
};

/** One sample of the UUV error during its survey. */
struct ErrorSample {
  double t_s = 0.0;      ///< [s] since the footprint was accepted
  double error_m = 0.0;  ///< [m] |UUV true - estimate| (horizontal)
  double bound_m = 0.0;  ///< [m] the UUV's own 1-sigma (largest axis of its navigation covariance)
};

/** Outcome of one batch run. */
struct BatchResult {
  bool complete = false;
  std::string final_state;
  std::string message;
  double t_complete_s = 0.0;                           ///< [s] from mission start
  double uav_survey_s = 0.0;                           ///< [s] footprint accepted -> UAV spiral done
  double uuv_survey_s = 0.0;                           ///< [s] footprint accepted -> UUV boustrophedon done
  double uuv_err_rms_m = 0.0;                          ///< [m] RMS of |UUV true - estimate| over the UUV survey
  double uuv_err_max_m = 0.0;                          ///< [m]
  double uuv_err_final_m = 0.0;                        ///< [m] at the end of the UUV survey
  double usv_min_standoff_m = 0.0;                     ///< [m] closest USV approach to the true footprint
  double usv_max_ship_m = 0.0;                         ///< [m] farthest USV distance from the command ship
  int range_fixes = 0;                                 ///< delivered to the UUV during the mission
  int pings = 0;                                       ///< CNA pings emitted
  std::vector<ErrorSample> error_series;               ///< every series_period_s during the UUV survey
  std::vector<ModelDisagreement> model_disagreements;  ///< per adaptive (greedy) CNA step
  unsigned footprint_rejections = 0;
  double footprint_error_m = 0.0;  ///< [m] max corner error of the accepted footprint
  std::vector<AcquiredEvent> acquired;
  std::vector<Vec3> usv_track;     ///< sampled 1 Hz
  std::vector<double> cna_deltas;  ///< [rad] heading change chosen at each CNA step (adaptive)
  int cna_steps_constrained = 0;   ///< CNA steps where some option was infeasible or penalised
};

/**
 * Run one mission to completion (or max_time_s).
 * @throws std::invalid_argument on a bad configuration.
 */
BatchResult runSurveyBatch(const BatchConfig& cfg);

}  // namespace mrobot
