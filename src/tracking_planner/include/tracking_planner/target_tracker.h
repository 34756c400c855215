#pragma once
/**
 * @file target_tracker.h
 * @brief The lead's estimator: groups the delivered range reports of each ping cycle and feeds
 *        the particle filter, either with the trilateration of three ranges (the thesis) or
 *        with the range likelihoods directly (option; also uses one or two ranges).
 */

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/particle_filter.h"
#include "tracking_planner/trilateration.h"
#include "tracking_planner/trial_world.h"

namespace tracking_planner {

enum class MeasurementMode {
  kTrilateration,    ///< thesis: a fix from >= 3 ranges of one cycle, fused as a position
  kRangeLikelihood,  ///< each detected range's likelihood (1, 2 or more ranges)
};
MeasurementMode measurementModeFromString(const std::string& s);  ///< "trilateration" | "ranges"
std::string toString(MeasurementMode m);

/** A range report as delivered to the lead (mirrors mrobot_msgs/RangeMeasurement). */
struct RangeReport {
  int cycle = 0;   ///< ping cycle index (reports of one cycle are fused together)
  int source = 0;  ///< index of the pinging vehicle/beacon
  Eigen::Vector2d source_position = Eigen::Vector2d::Zero();  ///< at ping time [m]
  double ping_time_s = 0.0;
  double reply_time_s = 0.0;
  double delivered_time_s = 0.0;
  bool detected = false;
  double range_m = 0.0;
  double sigma_m = 1.0;
};

struct TrackerConfig {
  MeasurementMode mode = MeasurementMode::kTrilateration;
  int expected_reports = 3;       ///< a cycle is complete when this many reports arrived
  double cycle_timeout_s = 10.0;  ///< ... or this long after its ping [s]
  /** Shift a fix by v-hat (t_now - t_measurement) to compensate the acoustic delays. */
  bool compensate_delay = false;
  /** Reject a trilateration fix whose range residual RMS exceeds this multiple of sigma. */
  double max_residual_sigma = 4.0;
  /** Re-initialise the cloud around a good fix whose Mahalanobis distance exceeds this [sigma],
   *  once a second fix consistent with it (reachable at max_speed_mps) confirms it. */
  double reinit_gate_sigma = 6.0;
  Eigen::Vector2d prior_position = Eigen::Vector2d(0.0, 1000.0);  ///< before any fix [m]
  double prior_sigma_m = 300.0;                                   ///< [m]
  bool reinit_on_first_fix = true;  ///< thesis Fig. 5.2: particles drawn around the 1st fix
  /**
   * Ranges mode with a sensor model set (setSensorModel): each report's likelihood uses the
   * channel's detection model at the particle, p(z | x) = P_t(x) N(z; |x - s|, sigma^2) +
   * P_F(x) / max_range for a detection and 1 - P_t(x) - P_F(x) for a miss (negative
   * information), P_t = P_D - P_F. false: Gaussian + uniform clutter mixture.
   */
  bool use_sensor_model = true;
  /**
   * Ranges mode: a cycle with two or more detected ranges but no consistent three-range fix
   * gives the intersection points of each pair of its rings (a pair's two solutions, mirror
   * images about the line through its sources; ringIntersections). They place the cloud as a
   * three-range fix does: around them at the first fix, and again when no particle explains any
   * of them in pair_confirmations consecutive such cycles, each candidate within reach at max
   * speed of one of the same two sensors' in the cycle before (a far three-range fix counts as
   * a confirmed link). The
   * cloud is re-drawn over the confirmed candidates (deduplicated), each weighted by
   * its posterior mass: the cycle's likelihood there (sensor model, misses included) x the
   * cloud's Gaussian prior x sqrt(det of its covariance). false: two-range cycles only ever
   * weight the particles, so a cloud that misses the rings' intersection (a 300 m prior
   * cloud against 1 m rings, one ring taken for a false alarm) stays lost until a three-range
   * fix.
   */
  bool range_pair_fixes = true;
  /** Far two-range candidates re-initialise after this many consecutive far cycles that chain
   *  (>= 2): one cycle's ring of a false alarm crosses a true ring anywhere, a chain of them
   *  rarely stays within reach. Links (and a far three-range fix) older than 3 cycle_timeout_s
   *  lapse. */
  int pair_confirmations = 3;
  TrilaterationOptions trilateration;
  ParticleFilterConfig filter;
  void validate() const;
};

/** Counters of what the tracker did with the reports. */
struct TrackerStats {
  int reports = 0, detections = 0, cycles = 0, fixes = 0, degenerate = 0, rejected = 0, range_updates = 0, reinits = 0;
  int pair_reinits = 0;  ///< of the reinits, those placed on two-range candidates (ranges mode)
};

class TargetTracker {
 public:
  TargetTracker(const TrackerConfig& config, std::uint64_t seed);
  /**
   * The sonar/ROC model the ranges mode evaluates per particle (same model as the simulated
   * channel). Not owned; must outlive the tracker; null disables it.
   */
  void setSensorModel(const AcousticChannel* channel) { sensor_ = channel; }
  /**
   * The water the target moves in (ranges mode): a particle or two-range candidate outside it
   * gets the likelihood floor (1e-12) once per cycle, so a mirror solution that walks out of
   * the basin dies. Not owned; must outlive the tracker; null or fewer than 3 vertices: none.
   */
  void setBoundary(const Polygon* boundary) { boundary_ = boundary; }
  /** Start from the prior at time t0 [s]. */
  void reset(double t0_s);
  /** Queue a delivered report (any order); processed by advanceTo(). */
  void addReport(const RangeReport& report);
  /**
   * Advance to `t_s`: complete cycles (all expected reports or timed out) are fused in order of
   * completion at their completion time, then the filter is predicted to t_s.
   */
  void advanceTo(double t_s);
  TrackerState state() const { return filter_.state(); }
  const ParticleFilter& filter() const { return filter_; }
  const TrackerStats& stats() const { return stats_; }
  const TrackerConfig& config() const { return config_; }
  /**
   * Change the number of reports that completes a ping cycle (e.g. after a sensor is lost,
   * TrackingMission lowers it by one). Cycles already pending are judged by the new value.
   * @throws std::invalid_argument if n < 1
   */
  void setExpectedReports(int n);

 private:
  /** The detected ranges of a cycle (see fuseCycle). */
  struct CycleRanges {
    std::vector<Eigen::Vector2d> anchors;  ///< sources [m]
    std::vector<double> ranges;            ///< [m]
    std::vector<RangeObservation> obs;     ///< the same as range observations
    double t_meas = 0.0;                   ///< mean reflection time [s] (0 without a detection)
  };
  /** What placeFix decided about a three-range fix. */
  enum class FixVerdict {
    kReinitialized,  ///< the cloud was re-drawn around it: the cycle is done
    kDropped,        ///< far and unconfirmed (trilateration mode): the cycle is done
    kRangesOnly,     ///< far and unconfirmed (ranges mode): fuse the ranges, not as a fix for v-hat
    kUse,            ///< inside the cloud's gate: fuse it
  };
  struct PairCandidate;  ///< a two-range position candidate (target_tracker.cpp)

  /** Fuse one ping cycle's reports at t_fuse: three-range fix, placeFix, pairFix, updateFilter. */
  void fuseCycle(int cycle, double t_fuse);
  /** Three or more ranges: trilaterate (shifted by `shift`); false if degenerate or inconsistent. */
  bool threeRangeFix(const CycleRanges& r, const Eigen::Vector2d& shift, TrilaterationResult& fix);
  /** First fix (thesis Fig. 5.2) or a fix far outside the cloud: re-initialise around it when
   *  confirmed (2-of-2), else hold it as pending. */
  FixVerdict placeFix(const TrilaterationResult& fix, double t_fuse);
  /** The measurement update of a cycle (fix, sensor-model or range likelihood per mode). */
  void updateFilter(const std::vector<RangeReport>& reps, CycleRanges& r, const Eigen::Vector2d& shift,
                    double heading_rad, const TrilaterationResult& fix, bool fix_ok, bool sensor_model);
  /**
   * The two-range position candidates of a cycle without a consistent three-range fix (see
   * TrackerConfig::range_pair_fixes): re-initialises the cloud over them and returns true, or
   * returns false (the cloud explains one of them, or a far candidate awaits confirmation).
   */
  bool pairFix(const std::vector<RangeReport>& reps, const Eigen::Vector2d& shift, double heading_rad, double t_fuse);
  /** Pairwise ring intersections of the detected ranges, off land. */
  std::vector<PairCandidate> pairCandidates(const std::vector<RangeReport>& reps, const Eigen::Vector2d& shift) const;
  /** Keeps the candidates a chain of far cycles (or a far three-range fix) confirms; false when
   *  the cloud explains one of them or none is confirmed yet (then they are pending). */
  bool confirmPairCandidates(std::vector<PairCandidate>& cands, double t_fuse);
  /** Re-draws the cloud over the confirmed candidates, weighted by their posterior mass. */
  void reinitializeFromPairs(std::vector<PairCandidate>& cands, const std::vector<RangeReport>& reps,
                             const Eigen::Vector2d& shift, double heading_rad, double t_fuse);
  /** Spread of a candidate for the gates [m]: its largest sigma with init_sigma_m added. */
  double candidateSigma(const PairCandidate& c) const;
  /** log p(reports | target at x) with the sensor model (detections and misses). */
  double cycleLogLikelihood(const std::vector<RangeReport>& reps, const Eigen::Vector2d& shift, double heading_rad,
                            double x, double y) const;
  /** The longest chain of far pair candidates (0: none) that ends within reach of `p`
   *  (at max speed since it was pending), among those not lapsed; with `sources` >= 0 only
   *  the candidates of that pair of sensors (a chain is one pair's rings, cycle after cycle). */
  int pendingSupport(const Eigen::Vector2d& p, double t_fuse, long sources = -1) const;
  TrackerConfig config_;
  ParticleFilter filter_;
  bool have_fix_ = false;
  bool has_pending_reinit_ = false;
  Eigen::Vector2d pending_reinit_ = Eigen::Vector2d::Zero();
  double pending_reinit_t_ = 0.0;
  struct PendingCandidate {
    Eigen::Vector2d position;
    int support = 1;   ///< consecutive far cycles chaining to it
    long sources = 0;  ///< the pair of sensors whose rings gave it (a * 2^20 + b)
  };
  std::vector<PendingCandidate> pending_pairs_;  ///< far two-range candidates awaiting confirmation
  double pending_pairs_t_ = 0.0;
  const AcousticChannel* sensor_ = nullptr;
  const Polygon* boundary_ = nullptr;
  std::map<int, std::vector<RangeReport>> pending_;
  TrackerStats stats_;
};

}  // namespace tracking_planner
