#pragma once
/**
 * @file detection_model.h
 * @brief From an active-sonar SNR to the detector's operating point (P_D, P_F).
 *
 * Thesis Sec. 5.2.1: "The detection outcome is determined by applying the probabilities P_D
 * and P_F from the optimization process of Eq. 4.30", i.e. the information-optimal point of
 * the ROC (Eq. 4.4) of the chapter-4 search channel, evaluated at the linear SNR of the ping.
 * The ROC/information measure and its optimiser live in search_planner (the project's model is
 * tracking_planner::makeInformationOptimalDetectionModel, world_acoustics.h); this header is
 * the small interface the world's channels take, so the sonar simulation does not depend on
 * how the operating point is computed.
 */

#include <memory>
#include <vector>

namespace vehicle_sims {

/** Detector operating point. */
struct DetectionOperatingPoint {
  double p_d = 0.0;  ///< probability of detection [0, 1]
  double p_f = 0.0;  ///< probability of false alarm [0, 1]
};

/** SNR [dB] -> operating point. Implementations must be deterministic and thread-compatible. */
class DetectionModel {
 public:
  virtual ~DetectionModel() = default;
  /** Operating point for a received SNR `snr_db` [dB] (converted to linear for the ROC). */
  virtual DetectionOperatingPoint operatingPoint(double snr_db) const = 0;
};

/**
 * Wraps another model in a lookup table over [min_db, max_db] with step `step_db`
 * (linear interpolation; clamped outside), because the information-optimal operating point
 * is a 1-D optimisation per call and the channel/planner evaluate it many times.
 */
class TabulatedDetectionModel : public DetectionModel {
 public:
  /** @throws std::invalid_argument if min_db >= max_db, step_db <= 0 or inner is null. */
  TabulatedDetectionModel(const std::shared_ptr<const DetectionModel>& inner, double min_db = -40.0,
                          double max_db = 80.0, double step_db = 0.1);
  DetectionOperatingPoint operatingPoint(double snr_db) const override;

 private:
  double min_db_, max_db_, step_db_;
  std::vector<DetectionOperatingPoint> table_;
};

}  // namespace vehicle_sims
