#pragma once
/**
 * @file acoustic_channel.h
 * @brief Simulated active-ranging sonar and modem link (thesis Sec. 5.2.1): two-way travel
 *        time ranging at c = 1500 m/s with sigma = 1 m noise, the detection outcome from the
 *        ROC operating point at the ping's SNR (Eq. 5.3), false alarms, ranging and
 *        communication delays, and delivery to the lead only above the one-way SNR (Eq. 5.4)
 *        threshold. ROS-free; used by TrackingMission and by acoustic_channel_node.
 */

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <random>

#include "vehicle_sims/acoustics.h"
#include "vehicle_sims/detection_model.h"

namespace vehicle_sims {

struct ChannelConfig {
  double sound_speed_mps = 1500.0;     ///< c [m/s]
  double range_sigma_m = 1.0;          ///< TWTT range noise 1-sigma [m] ("1 m variance")
  double max_range_m = 6000.0;         ///< listening window; false-alarm ranges ~ U(0, max) [m]
  double comm_snr_threshold_db = 0.0;  ///< one-way SNR must exceed this to deliver [dB] (SNR > 1 linear)
  double modem_latency_s = 0.0;        ///< extra fixed modem/packet latency per relayed report [s]
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** One ping of one source and what the lead receives. */
struct PingOutcome {
  int source = 0;                  ///< index of the pinging vehicle/beacon
  double ping_time_s = 0.0;        ///< emission time [s]
  double reflection_time_s = 0.0;  ///< when the wavefront met the target [s]
  double reply_time_s = 0.0;       ///< when the echo is heard at the source [s]
  double delivered_time_s = 0.0;   ///< when the report reaches the lead [s] (valid if delivered)
  Eigen::Vector2d source_position = Eigen::Vector2d::Zero();  ///< at ping time [m]
  double true_range_m = 0.0;                                  ///< source -> target at reflection [m]
  double snr_db = 0.0;                                        ///< active SNR, Eq. 5.3 [dB]
  double p_d = 0.0, p_f = 0.0;                                ///< operating point used
  bool detected = false;                                      ///< the detector fired (target echo or false alarm)
  bool false_alarm = false;                                   ///< the detection was not the target (simulator truth)
  double range_m = 0.0;                                       ///< reported range [m] (valid if detected)
  double comm_range_m = 0.0;                                  ///< source -> lead distance at reply time [m]
  double comm_snr_db = 0.0;  ///< one-way SNR of the relay, Eq. 5.4 [dB] (inf for the lead)
  bool delivered = false;    ///< reached the lead (one-way SNR above threshold)
};

/** Target truth as seen by the channel: position and heading as functions of time. */
struct TargetTruth {
  std::function<Eigen::Vector2d(double)> position_at;  ///< [m] at time [s]
  std::function<double(double)> heading_at;            ///< [rad] at time [s]
};

class AcousticChannel {
 public:
  /** @throws std::invalid_argument for an invalid config or a null detection model. */
  AcousticChannel(const AcousticConfig& acoustics, const ChannelConfig& config,
                  std::shared_ptr<const DetectionModel> detection);

  /**
   * Simulate one ping of `source` (index, at `source_position`, stationary during the TWTT)
   * emitted at `t_ping_s`. The reflection time solves |p_T(t) - s| = c (t - t_ping)
   * (fixed point); reply = t_ping + 2 (t_refl - t_ping). Outcome per ping: target echo with
   * probability P_D - P_F (range = true + N(0, sigma^2)), false alarm with probability P_F
   * (range ~ U(0, max_range)), otherwise a miss; (P_D, P_F) from the detection model at the
   * active SNR (Eq. 5.3, aspect at reflection). Relay to the lead at `lead_position`: delivered
   * at reply + d / c + latency when the one-way SNR (Eq. 5.4) over d exceeds the threshold;
   * `source_is_lead` -> delivered at reply time.
   */
  PingOutcome ping(int source, const Eigen::Vector2d& source_position, double t_ping_s, const TargetTruth& target,
                   const Eigen::Vector2d& lead_position, bool source_is_lead, std::mt19937_64& rng) const;

  /** True if a one-way message over `distance_m` is received (Eq. 5.4 above threshold). */
  bool commLinkUp(double distance_m) const;
  /** Probability that a ping at `range_m`, aspect `aspect_rad` yields the target echo (P_D - P_F). */
  double targetDetectionProbability(double range_m, double aspect_rad) const;

  const AcousticModel& acoustics() const { return model_; }
  const ChannelConfig& config() const { return config_; }
  const DetectionModel& detection() const { return *detection_; }
  std::shared_ptr<const DetectionModel> detectionPtr() const { return detection_; }

 private:
  AcousticModel model_;
  ChannelConfig config_;
  std::shared_ptr<const DetectionModel> detection_;
};

}  // namespace vehicle_sims
