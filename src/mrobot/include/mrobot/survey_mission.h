#pragma once
/**
 * @file survey_mission.h
 * The multi-domain survey mission engine (thesis Fig. 3.2): initial UAV survey -> target
 * footprint -> UAV spiral and UUV boustrophedon plans -> waypoints dispatched one at a time
 * -> team rendezvous -> complete; the USV is steered as a CNA (Algorithm 1) meanwhile.
 * ROS-free and time-driven (double seconds): the ROS node and the batch study call step().
 */
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mrobot/boustrophedon_planner.h"
#include "mrobot/world_model.h"
#include "mrobot/cna_planner.h"
#include "mrobot/uav_spiral_planner.h"
#include "mrobot/waypoint.h"

namespace mrobot {

/** How the USV supports the team. */
enum class UsvMode {
  kAdaptive,  ///< Algorithm 1 heading planner + CNA ranging
  kStation,   ///< hold a station (waypoint), CNA ranging
  kCircle,    ///< fixed circle around the target, CNA ranging
  kNone,      ///< hold a station, no ranging (UUV on dead reckoning only)
};
/** "adaptive" | "station" | "circle" | "none". @throws std::invalid_argument naming the value. */
UsvMode usvModeFromString(const std::string& s);
std::string toString(UsvMode m);

struct SurveyMissionConfig {
  // What the command ship reports about the target before the survey.
  Vec2 reported_position{0.0, 0.0};     ///< [m] reported target position
  double reported_length_m = 2.4;       ///< [m]
  double reported_width_m = 1.4;        ///< [m]
  double reported_height_m = 0.2;       ///< [m] freeboard (maps the image onto the deck plane)
  double reported_draft_m = 0.2;        ///< [m]
  double report_uncertainty_m = 0.5;    ///< [m] radius the initial image must cover
  double max_footprint_offset_m = 2.0;  ///< [m] reject a footprint farther than this from the report

  Environment environment;
  CameraModel camera;
  double initial_survey_altitude_m = 0.0;  ///< [m] 0: lowest altitude that sees the report area
  double initial_acceptance_diameter_m = 0.5;

  UavSpiralConfig uav;
  BoustrophedonConfig uuv;
  CnaConfig cna;
  UsvMode usv_mode = UsvMode::kAdaptive;
  double circle_radius_m = 4.0;      ///< [m] kCircle: radius about the target centre
  double circle_gain = 1.0;          ///< [1/m] kCircle: radial correction gain
  double circle_period_s = 1.0;      ///< [s] kCircle: heading command period
  std::optional<Vec2> station;       ///< kStation/kNone: station (default: USV start)
  double range_period_s = 10.0;      ///< [s] CNA ping period
  double uuv_route_speed_mps = 1.0;  ///< [m/s] horizon CNA: UUV speed along its planned route

  Vec3 rendezvous_uav{-3.0, 0.0, 3.0};            ///< [m]
  Vec3 rendezvous_usv{-4.0, 0.0, 0.0};            ///< [m]
  Vec3 rendezvous_uuv{-4.0, 1.5, -1.0};           ///< [m]
  double rendezvous_acceptance_diameter_m = 1.0;  ///< [m]
  double usv_acceptance_diameter_m = 1.0;         ///< [m] USV station/detour waypoints
  double resend_period_s = 5.0;                   ///< [s] re-send the waypoint in progress (0: never)
  double usv_steer_period_s = 2.0;                ///< [s] rendezvous: heading-steering period of the USV
  double usv_switch_heading_rad = 0.5;            ///< [rad] rendezvous: hand over to the waypoint when the
                                                  ///< USV points within this of a clear straight line

  /** @throws std::invalid_argument naming the bad field (sub-configs included). */
  void validate() const;
};

/** Reported (navigation) state of one vehicle. */
struct VehicleObs {
  bool valid = false;
  Pose3 pose;  ///< [m, rad] `map`
};
struct TeamObs {
  VehicleObs uav, usv, uuv;
};

/** What the harness must do after a step. */
struct MissionCommands {
  std::vector<Waypoint> waypoints;        ///< send each to its vehicle now
  std::optional<double> usv_heading_rad;  ///< send to /usv/cmd_heading
  std::vector<Waypoint> photos;           ///< photo waypoints just acquired: publish the image
  bool footprint_needed = false;          ///< submit a footprint from the current UAV image
  bool cna_ping = false;                  ///< the USV modem pings the UUV now (CNA ranging)
  bool status_changed = false;
};

enum class SurveyState { kWaitForTeam, kUavInitialSurvey, kFootprint, kSurvey, kRendezvous, kComplete };
std::string toString(SurveyState s);

/** One acquired waypoint (log). */
struct AcquiredEvent {
  std::string vehicle;
  std::string phase;  ///< "initial" | "survey" | "rendezvous" | "station"
  unsigned index = 0;
  double t_s = 0.0;
};

class SurveyMission {
 public:
  /** @throws std::invalid_argument on a bad config (the mission must not start). */
  explicit SurveyMission(const SurveyMissionConfig& cfg);

  /** Advance the state machine at time t_s [s] with the latest reported poses. */
  MissionCommands step(double t_s, const TeamObs& obs);

  /**
   * Offer the footprint measured by the UAV (state kFootprint). Validated (inside the
   * environment, near the report) and planned; on failure the mission stays in kFootprint
   * (the UAV keeps hovering) and `error` explains why.
   * @return true if accepted and the survey plans were made.
   */
  bool submitFootprint(const Footprint& fp, std::string* error);

  /** The vehicle's simulator echoed waypoint `index` (alternative acquisition signal). */
  void notifyWaypointReached(const std::string& vehicle, unsigned index);
  /** A CNA range fix was delivered to the UUV (the range channel's report). */
  void notifyRangeFix(bool delivered);
  /** Ellipse vs EKF choice at every adaptive CNA step so far (same situations for both). */
  const std::vector<ModelDisagreement>& modelDisagreements() const { return disagreements_; }
  /** Re-send the current waypoint of `vehicle` on the next step (e.g. its simulator restarted). */
  void requestResend(const std::string& vehicle);

  SurveyState state() const { return state_; }
  const std::string& message() const { return message_; }
  /** Acquired / total waypoints of the whole mission (plan totals grow once planned). */
  unsigned acquiredCount() const;
  unsigned totalCount() const;
  double progress() const;
  /** true while the USV should ping the UUV (CNA ranging). */
  bool rangingActive() const;

  /** Plan of a vehicle ("uav" | "uuv" | "usv") in the current phase, and the current waypoint. */
  const WaypointList& plan(const std::string& vehicle) const;
  std::optional<Waypoint> currentWaypoint(const std::string& vehicle) const;
  const WaypointList& surveyPlan(const std::string& vehicle) const;
  const std::optional<Footprint>& footprint() const { return footprint_; }
  TargetRegion targetRegion() const;
  const std::vector<AcquiredEvent>& acquired() const { return log_; }
  const std::vector<HeadingOption>& lastCnaOptions() const { return last_options_; }
  const CnaPlanner& cna() const { return cna_; }
  const SurveyMissionConfig& config() const { return cfg_; }
  /** [s] time stamps: start, footprint accepted, UAV / UUV survey done, complete (NaN until then). */
  double tStart() const { return t_start_; }
  double tFootprint() const { return t_footprint_; }
  double tUavDone() const { return t_uav_done_; }
  double tUuvDone() const { return t_uuv_done_; }
  double tComplete() const { return t_complete_; }
  unsigned footprintRejections() const { return footprint_rejections_; }
  double initialSurveyAltitude() const { return initial_alt_m_; }

 private:
  struct Track {
    std::string vehicle;
    std::string phase;
    WaypointList plan;
    std::size_t index = 0;
    bool reached_flag = false;
    bool resend = false;
    double last_sent_s = -1e18;
    bool done() const { return index >= plan.size(); }
  };
  void setPlan(Track& tr, const std::string& phase, WaypointList plan);
  bool advance(Track& tr, double t, const VehicleObs& obs, MissionCommands* out);
  void dispatch(Track& tr, double t, MissionCommands* out);
  void usvSupport(double t, const TeamObs& obs, MissionCommands* out);
  /** Adaptive USV: one CNA step (Sec. 3.3) when its period has come. */
  void cnaSupport(double t, const TeamObs& obs, const TargetRegion& region, MissionCommands* out);
  /** Leaves kWaitForTeam once every vehicle has reported: the UAV flies the initial survey. */
  void startWhenTeamReady(double t, const TeamObs& obs, MissionCommands* out);
  /** The per-state advance of the vehicles' tracks and the state transitions they cause. */
  void advancePhase(double t, const TeamObs& obs, MissionCommands* out);
  void enterRendezvous(double t, const TeamObs& obs, MissionCommands* out);
  WaypointList usvDetour(const Vec2& from, const Vec3& goal, double acc_diam) const;
  void steerUsvToRendezvous(double t, const TeamObs& obs, MissionCommands* out);
  bool straightClear(const Vec2& from, const Vec2& to) const;
  Track& track(const std::string& v);
  const Track& track(const std::string& v) const;

  SurveyMissionConfig cfg_;
  CnaPlanner cna_;
  SurveyState state_ = SurveyState::kWaitForTeam;
  std::string message_ = "waiting for the poses of uav, usv and uuv";
  std::map<std::string, Track> tracks_;
  std::map<std::string, WaypointList> survey_plans_;
  std::optional<Footprint> footprint_;
  double initial_alt_m_ = 0.0;
  unsigned acquired_ = 0;
  unsigned footprint_rejections_ = 0;
  std::vector<AcquiredEvent> log_;
  std::vector<HeadingOption> last_options_;
  std::vector<ModelDisagreement> disagreements_;
  double next_ping_s_ = -1e18;
  // CNA bookkeeping
  double next_cna_s_ = -1e18;
  double next_circle_s_ = -1e18;
  bool usv_steering_ = false;  ///< rendezvous: USV steered by heading until its line is clear
  double next_steer_s_ = -1e18;
  bool cna_started_ = false;
  bool range_since_commit_ = false;
  std::map<std::string, Vec3> cna_prev_pos_;
  double cna_prev_t_ = 0.0;
  std::optional<Vec2> station_;
  double t_last_ = 0.0;
  double t_start_, t_footprint_, t_uav_done_, t_uuv_done_, t_complete_;
};

}  // namespace mrobot
