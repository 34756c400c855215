#include "vehicle_sims/survey_range_channel.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vehicle_sims {

void SurveyRangeChannelConfig::validate() const {
  auto bad = [](const std::string& f, double v) {
    std::ostringstream os;
    os << "range_channel." << f << " (got " << v << ")";
    throw std::invalid_argument(os.str());
  };
  if (model != "ideal" && model != "acoustic")
    throw std::invalid_argument("range_channel.model: unknown model '" + model + "' (use 'ideal' or 'acoustic')");
  if (!(acoustic_range_m > 0.0) || !std::isfinite(acoustic_range_m))
    bad("acoustic_range_m must be > 0 and finite", acoustic_range_m);
  if (!(range_sigma_m > 0.0) || !std::isfinite(range_sigma_m))
    bad("range_sigma_m must be > 0 and finite", range_sigma_m);
  if (!(sound_speed_mps > 0.0) || !std::isfinite(sound_speed_mps)) bad("sound_speed_mps must be > 0", sound_speed_mps);
  if (!(modem_latency_s >= 0.0) || !std::isfinite(modem_latency_s))
    bad("modem_latency_s must be >= 0", modem_latency_s);
  if (!std::isfinite(comm_snr_threshold_db)) bad("comm_snr_threshold_db must be finite", comm_snr_threshold_db);
  if (model == "acoustic") acoustics.validate();
}

SurveyRangeChannel::SurveyRangeChannel(const SurveyRangeChannelConfig& cfg, std::uint64_t seed,
                                       std::shared_ptr<const DetectionModel> detection)
    : cfg_(cfg), rng_(seed) {
  cfg_.validate();
  if (cfg_.model == "acoustic") {
    if (!detection) throw std::invalid_argument("range_channel.model 'acoustic' needs a detection model");
    acoustics_ = std::make_unique<AcousticModel>(cfg_.acoustics);
    detection_ = std::move(detection);
  }
}

double SurveyRangeChannel::deliveryProbability(double range_m) const {
  if (!(range_m >= 0.0) || range_m > cfg_.acoustic_range_m) return 0.0;
  if (!acoustics_) return 1.0;
  const double snr = acoustics_->oneWaySnrDb(range_m);  // Eq. 5.4
  if (!(snr > cfg_.comm_snr_threshold_db)) return 0.0;
  return std::clamp(detection_->operatingPoint(snr).p_d, 0.0, 1.0);
}

std::optional<RangeDelivery> SurveyRangeChannel::ping(double t, const Eigen::Vector3d& s, const Eigen::Vector3d& r) {
  if (!std::isfinite(t) || !s.allFinite() || !r.allFinite()) return std::nullopt;
  const double d = (r - s).norm();
  // Draw both numbers on every ping so a dropout does not shift the noise of later pings.
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double u = u01(rng_);
  const double n = n01(rng_);
  if (u >= deliveryProbability(d)) return std::nullopt;
  RangeDelivery out;
  out.ping_time_s = t;
  out.deliver_time_s = acoustics_ ? t + d / cfg_.sound_speed_mps + cfg_.modem_latency_s : t;
  out.source_position = s;
  out.range_m = std::max(0.0, d + cfg_.range_sigma_m * n);
  out.sigma_m = cfg_.range_sigma_m;
  return out;
}

SurveyRangeChannelConfig loadSurveyRangeChannelConfig(const ParamSource& p, double default_acoustic_range_m) {
  SurveyRangeChannelConfig c;
  c.acoustic_range_m = default_acoustic_range_m;
  p.get("range_sigma_m", &c.range_sigma_m);
  p.get("range_channel.model", &c.model);
  p.get("range_channel.acoustic_range_m", &c.acoustic_range_m);
  p.get("range_channel.range_sigma_m", &c.range_sigma_m);
  p.get("range_channel.sound_speed_mps", &c.sound_speed_mps);
  p.get("range_channel.modem_latency_s", &c.modem_latency_s);
  p.get("range_channel.comm_snr_threshold_db", &c.comm_snr_threshold_db);
  auto& a = c.acoustics;
  p.get("range_channel.acoustics.frequency_khz", &a.frequency_khz);
  p.get("range_channel.acoustics.power_w", &a.power_w);
  p.get("range_channel.acoustics.temperature_c", &a.temperature_c);
  p.get("range_channel.acoustics.salinity_ppt", &a.salinity_ppt);
  p.get("range_channel.acoustics.ph", &a.ph);
  p.get("range_channel.acoustics.depth_m", &a.depth_m);
  p.get("range_channel.acoustics.noise_level_db", &a.noise_level_db);
  std::string spreading = toString(a.spreading);
  p.get("range_channel.acoustics.spreading", &spreading);
  a.spreading = spreadingFromString(spreading);
  p.get("range_channel.acoustics.transition_range_m", &a.transition_range_m);
  c.validate();
  return c;
}

}  // namespace vehicle_sims
