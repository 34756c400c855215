#include "vehicle_sims/acoustic_channel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vehicle_sims {

void ChannelConfig::validate() const {
  if (!(sound_speed_mps > 0.0)) throw std::invalid_argument("channel: sound_speed_mps must be > 0");
  if (!(range_sigma_m > 0.0)) throw std::invalid_argument("channel: range_sigma_m must be > 0");
  if (!(max_range_m > 0.0)) throw std::invalid_argument("channel: max_range_m must be > 0");
  if (!std::isfinite(comm_snr_threshold_db))
    throw std::invalid_argument("channel: comm_snr_threshold_db must be finite");
  if (!(modem_latency_s >= 0.0)) throw std::invalid_argument("channel: modem_latency_s must be >= 0");
}

AcousticChannel::AcousticChannel(const AcousticConfig& acoustics, const ChannelConfig& config,
                                 std::shared_ptr<const DetectionModel> detection)
    : model_(acoustics), config_(config), detection_(std::move(detection)) {
  config_.validate();
  if (!detection_) throw std::invalid_argument("channel: detection model is null");
}

bool AcousticChannel::commLinkUp(double distance_m) const {
  return model_.oneWaySnrDb(distance_m) > config_.comm_snr_threshold_db;
}

double AcousticChannel::targetDetectionProbability(double range_m, double aspect_rad) const {
  const DetectionOperatingPoint op = detection_->operatingPoint(model_.activeSnrDb(range_m, aspect_rad));
  return std::max(0.0, op.p_d - op.p_f);
}

PingOutcome AcousticChannel::ping(int source, const Eigen::Vector2d& source_position, double t_ping_s,
                                  const TargetTruth& target, const Eigen::Vector2d& lead_position, bool source_is_lead,
                                  std::mt19937_64& rng) const {
  if (!source_position.allFinite() || !std::isfinite(t_ping_s))
    throw std::invalid_argument("channel: ping source position/time not finite");
  PingOutcome o;
  o.source = source;
  o.ping_time_s = t_ping_s;
  o.source_position = source_position;
  const double c = config_.sound_speed_mps;
  // Reflection time: tau = |p_T(t_ping + tau) - s| / c (contraction: target speed << c).
  double tau = (target.position_at(t_ping_s) - source_position).norm() / c;
  for (int i = 0; i < 5; ++i) tau = (target.position_at(t_ping_s + tau) - source_position).norm() / c;
  o.reflection_time_s = t_ping_s + tau;
  o.reply_time_s = t_ping_s + 2.0 * tau;
  o.true_range_m = c * tau;
  const Eigen::Vector2d pt = target.position_at(o.reflection_time_s);
  const double aspect =
      aspectAngleRad(pt.x(), pt.y(), target.heading_at(o.reflection_time_s), source_position.x(), source_position.y());
  o.snr_db = model_.activeSnrDb(o.true_range_m, aspect);
  const DetectionOperatingPoint op = detection_->operatingPoint(o.snr_db);
  o.p_d = op.p_d;
  o.p_f = op.p_f;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double u = u01(rng);
  const double p_target = std::max(0.0, op.p_d - op.p_f);
  if (u < p_target) {
    o.detected = true;
    o.range_m = std::max(0.0, o.true_range_m + config_.range_sigma_m * n01(rng));
  } else if (u < p_target + op.p_f) {
    o.detected = true;
    o.false_alarm = true;
    o.range_m = config_.max_range_m * u01(rng);
  }
  if (source_is_lead) {
    o.comm_range_m = 0.0;
    o.comm_snr_db = std::numeric_limits<double>::infinity();
    o.delivered = true;
    o.delivered_time_s = o.reply_time_s;
  } else {
    o.comm_range_m = (lead_position - source_position).norm();
    o.comm_snr_db = model_.oneWaySnrDb(o.comm_range_m);
    o.delivered = o.comm_snr_db > config_.comm_snr_threshold_db;
    o.delivered_time_s = o.reply_time_s + o.comm_range_m / c + config_.modem_latency_s;
  }
  return o;
}

}  // namespace vehicle_sims
