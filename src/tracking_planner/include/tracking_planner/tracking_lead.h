#pragma once
/**
 * @file tracking_lead.h
 * @brief The lead UUV's tracking engine (thesis ch. 5, Fig. 5.6), shared by the batch world
 *        (TrackingMission) and the ROS node (mrobot's TrackingMissionRos): range reports ->
 *        ping cycles -> TargetTracker (particle filter, with the channel's sensor model) ->
 *        TrackingPlanner -> validated team plans. ROS-free; time is double seconds since the
 *        mission start.
 *
 * Usage (both harnesses):
 * @code
 *   TrackingLead lead(cfg, seed, makePlanner(cfg.planner, cfg));
 *   // as reports are delivered:   lead.addReport(report, t_now);
 *   // at every event time t:      lead.advanceTo(t);
 *   //                             if (lead.planDue()) plan = lead.plan(team_positions, headings);
 *   //                             lead.sampleError(truth);       // evaluation only
 * @endcode
 *
 * Seeding: every random stream of a mission is derived from its one seed by deriveSeed()
 * (channel, tracker, planner), so the simulated channel (batch world or acoustic_channel_node)
 * and the lead draw the same numbers in both harnesses.
 *
 * Liveness: a report whose ping time lies outside [t - report_window_s, t + report_future_s]
 * of the lead's clock is rejected and counted (it could otherwise open a ping cycle whose
 * timeout never comes and hold every later cycle); delivery and reply times are clamped to
 * [ping time, t]; a mission in which no ping cycle completes for stall_timeout_s goes to a
 * sticky fault (fault() names the reason).
 */

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tracking_planner/planners.h"
#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/target_tracker.h"
#include "tracking_planner/trial_config.h"

namespace tracking_planner {

/** The independent random streams of one tracking mission. */
enum class SeedStream : std::uint32_t { kChannel = 1, kTracker = 2, kPlannerRng = 3, kPlannerReset = 4 };

/** Seed of `stream` derived from the mission seed (std::seed_seq over both halves + stream). */
std::uint64_t deriveSeed(std::uint64_t seed, SeedStream stream);

/** Mission length [s]: until the target reaches end_x, capped by max_duration_s. */
double missionDuration(const TrackingMissionConfig& config);

/** Liveness limits of the lead (see the file comment). */
struct LeadOptions {
  /** [s] a report pinged longer ago than this is rejected. 60 s = six ping periods: well
   *  beyond the longest genuine delay (two-way travel over the 7 km basin, ~9.5 s, plus the
   *  relay, ~4.7 s, plus the cycle timeout of 10 s). */
  double report_window_s = 60.0;
  /** [s] a report pinged later than the lead's clock by more than this is rejected (a real
   *  report is never from the future; the margin absorbs clock quantisation). */
  double report_future_s = 1.0;
  /** [s] FAULT when no ping cycle has completed for this long (0 = never). 300 s = 30 ping
   *  periods in which neither an echo nor a miss report reached the lead. */
  double stall_timeout_s = 300.0;
  /** @throws std::invalid_argument naming the field */
  void validate() const;
};

/** What the lead did with one report. */
enum class ReportVerdict {
  kAccepted,
  kBeforeStart,    ///< pinged before the mission started (not an error, not counted)
  kOutOfWindow,    ///< ping time outside the window around the lead's clock
  kInvalid,        ///< non-finite position/range, negative range or sigma
  kUnknownSource,  ///< source index outside the team
  kLostSource,     ///< from a sensor the lead has declared lost
};
std::string toString(ReportVerdict v);

/** Counters of the lead (MissionStatus fields). */
struct LeadCounters {
  int accepted = 0;        ///< reports given to the tracker
  int rejected = 0;        ///< reports and plans refused by validation
  int out_of_window = 0;   ///< ... of which reports outside the ping window
  int before_start = 0;    ///< reports of pings before the start (ignored)
  int plans = 0;           ///< team plans issued
  int rejected_plans = 0;  ///< planner outputs refused by validation
};

class TrackingLead {
 public:
  /**
   * @param config    validated mission (throws std::invalid_argument otherwise)
   * @param seed      mission seed (deriveSeed() streams kTracker, kPlannerRng, kPlannerReset)
   * @param planner   team planner; null -> StationaryPlanner
   * @param detection SNR -> (P_D, P_F) model of the lead's sensor model; null ->
   *                  makeInformationOptimalDetectionModel(config.detection_dof, config.detection_prior)
   */
  TrackingLead(const TrackingMissionConfig& config, std::uint64_t seed,
               std::shared_ptr<TrackingPlanner> planner = nullptr,
               std::shared_ptr<const DetectionModel> detection = nullptr, const LeadOptions& options = {});
  TrackingLead(const TrackingLead&) = delete;
  TrackingLead& operator=(const TrackingLead&) = delete;

  /**
   * A delivered report, received at the lead's time t_now_s [s]; queued until advanceTo()
   * passes its delivery time. Its cycle is assigned from its ping time (reports of one ping
   * share it); `cycle` of the argument is ignored.
   * Never throws: bad reports are counted and their verdict returned.
   */
  ReportVerdict addReport(RangeReport report, double t_now_s);
  /**
   * Advance to t_s [s]: queued reports join the tracker at their delivery times and the
   * tracker steps through every delivery and ping time (first_ping_s + k ping_period_s) up to
   * t_s, fusing complete or timed-out cycles; then the stall check.
   */
  void advanceTo(double t_s);
  /** Lead's clock [s] (last advanceTo). */
  double time() const { return t_; }

  /** True when the planning period has elapsed at time(). */
  bool planDue() const;
  /** Time of the next plan [s]. */
  double nextPlanTime() const { return next_plan_; }
  /**
   * Ask the planner at time() (call when planDue()). `positions`/`headings` hold the whole
   * team (index = sensor index); only active sensors are shown to the planner. Returns one
   * list per sensor (a lost sensor's list empty) when the planner replans, else nullopt.
   * @throws std::invalid_argument if the inputs do not match the team or the planner's output
   *         is malformed (wrong number of lists, non-finite waypoint); counted as rejected,
   *         the current plan stands.
   */
  std::optional<TeamPlan> plan(const std::vector<Eigen::Vector2d>& positions, const std::vector<double>& headings);

  /** Sensor `index` is lost (fault trial): its reports are refused, a cycle needs one fewer. */
  void loseSensor(int index);
  bool sensorActive(std::size_t i) const { return i < active_.size() && active_[i]; }
  std::vector<std::size_t> activeSensors() const;

  /** Record the estimate error against the truth at time() (evaluation, as the thesis). */
  double sampleError(const Eigen::Vector2d& truth);
  /** sqrt(mean squared sampled error) [m] (0 before any sample). */
  double rmse() const;
  int errorSamples() const { return error_samples_; }

  /** Fixes so far (MissionStatus.fixes): trilateration fixes used by the filter. */
  int fixes() const { return tracker_.stats().fixes; }
  /** Sticky fault reason (empty while healthy). */
  const std::string& fault() const { return fault_; }
  bool mobile() const { return mobile_; }

  const TargetTracker& tracker() const { return tracker_; }
  const AcousticChannel& sensorModel() const { return sensor_model_; }
  const TrackingPlanner& planner() const { return *planner_; }
  const LeadCounters& counters() const { return counters_; }
  const TrackingMissionConfig& config() const { return config_; }
  const LeadOptions& options() const { return options_; }
  double duration() const { return duration_; }

 private:
  TrackingMissionConfig config_;
  LeadOptions options_;
  std::shared_ptr<TrackingPlanner> planner_;
  AcousticChannel sensor_model_;
  TargetTracker tracker_;
  std::mt19937_64 planner_rng_;
  bool mobile_ = false;
  double duration_ = 0.0;
  double t_ = 0.0, next_plan_ = 0.0, next_ping_event_ = 0.0;
  std::deque<RangeReport> queue_;  ///< accepted, not yet given to the tracker; by delivery time
  std::vector<bool> active_;
  LeadCounters counters_;
  int cycles_seen_ = 0;
  double last_progress_t_ = 0.0;
  std::string fault_;
  double sq_error_sum_ = 0.0;
  int error_samples_ = 0;
};

}  // namespace tracking_planner
