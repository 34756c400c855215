#pragma once
/**
 * @file survey_range_channel.h
 * The acoustic link of the survey's CNA ranging (USV modem -> UUV modem), as the world sees
 * it: it reads both vehicles' true positions, decides whether the ping gets through and when
 * the range reaches the UUV. "ideal": every ping within the acoustic range arrives at once;
 * "acoustic": the tracking channel's physics (one-way SNR by the sonar equation, thesis
 * Eq. 5.4, the detection model's P_D at that SNR, travel time at the sound speed plus a fixed
 * modem latency). ROS-free: used by the lockstep survey batch and by
 * survey_range_channel_node, so both harnesses draw the same dropouts and delays.
 */
#include <memory>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Core>

#include <vehicle_sims/acoustics.h>
#include <vehicle_sims/detection_model.h>

#include "vehicle_sims/param_source.h"

namespace vehicle_sims {

struct SurveyRangeChannelConfig {
  std::string model = "ideal";         ///< "ideal" | "acoustic"
  double acoustic_range_m = 100.0;     ///< [m] no range beyond this slant range (both models)
  double range_sigma_m = 0.05;         ///< [m] 1-sigma Gaussian range noise
  double sound_speed_mps = 1500.0;     ///< [m/s] "acoustic": travel time d / c
  double modem_latency_s = 0.0;        ///< [s] "acoustic": decode/packet latency after arrival
  double comm_snr_threshold_db = 0.0;  ///< [dB] "acoustic": one-way SNR (Eq. 5.4) must exceed this
  AcousticConfig acoustics;            ///< "acoustic": sonar-equation environment
  /** @throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/**
 * The survey config's `range_sigma_m` and `range_channel.*` keys (the batch tool's YAML files
 * and survey_range_channel_node's private parameters alike); `default_acoustic_range_m` is the
 * survey's `cna.acoustic_range_m`, which `range_channel.acoustic_range_m` overrides.
 * @throws std::invalid_argument naming the file and key of a mistyped or invalid value
 */
SurveyRangeChannelConfig loadSurveyRangeChannelConfig(const ParamSource& p, double default_acoustic_range_m);

/** One ping that got through. */
struct RangeDelivery {
  double ping_time_s = 0.0;                                   ///< [s] emission
  double deliver_time_s = 0.0;                                ///< [s] the UUV has the range (ping + d / c + latency)
  Eigen::Vector3d source_position = Eigen::Vector3d::Zero();  ///< [m] USV at ping time
  double range_m = 0.0;                                       ///< [m] measured slant range
  double sigma_m = 0.0;                                       ///< [m]
};

class SurveyRangeChannel {
 public:
  /**
   * `detection`: the detector's operating point at a ping's SNR (the project's is
   * tracking_planner::makeInformationOptimalDetectionModel()); used by "acoustic" only.
   * @throws std::invalid_argument on a bad config, or a null `detection` for "acoustic".
   */
  SurveyRangeChannel(const SurveyRangeChannelConfig& cfg, std::uint64_t seed,
                     std::shared_ptr<const DetectionModel> detection = nullptr);
  /**
   * One ping at t_s from the true source to the true receiver [m]. nullopt: dropped (out of
   * range, below the SNR threshold, or not detected with probability 1 - P_D).
   */
  std::optional<RangeDelivery> ping(double t_s, const Eigen::Vector3d& source_true,
                                    const Eigen::Vector3d& receiver_true);
  /** Probability that a ping over `range_m` [m] gets through (0 beyond the acoustic range). */
  double deliveryProbability(double range_m) const;
  const SurveyRangeChannelConfig& config() const { return cfg_; }

 private:
  SurveyRangeChannelConfig cfg_;
  std::unique_ptr<AcousticModel> acoustics_;
  std::shared_ptr<const DetectionModel> detection_;
  std::mt19937_64 rng_;
};

}  // namespace vehicle_sims
