#pragma once
/**
 * @file world_acoustics.h
 * @brief The world's acoustics as the tracking planner uses them: vehicle_sims' sonar
 *        equation (Eqs. 5.3-5.6), acoustic channel (Sec. 5.2.1) and detection-model interface,
 *        and the detector's operating point from search_planner's information-optimal ROC
 *        optimiser (Eq. 4.30). The planner predicts with the same physics the world draws
 *        from: the world's nodes and batch worlds link the same vehicle_sims core.
 */

#include <memory>

#include "vehicle_sims/acoustic_channel.h"
#include "vehicle_sims/acoustics.h"
#include "vehicle_sims/detection_model.h"

namespace tracking_planner {

using vehicle_sims::AcousticChannel;
using vehicle_sims::AcousticConfig;
using vehicle_sims::AcousticModel;
using vehicle_sims::aspectAngleRad;
using vehicle_sims::AspectModel;
using vehicle_sims::aspectModelFromString;
using vehicle_sims::ChannelConfig;
using vehicle_sims::DetectionModel;
using vehicle_sims::DetectionOperatingPoint;
using vehicle_sims::PingOutcome;
using vehicle_sims::Spreading;
using vehicle_sims::spreadingFromString;
using vehicle_sims::TabulatedDetectionModel;
using vehicle_sims::targetStrengthDb;
using vehicle_sims::TargetTruth;
using vehicle_sims::toString;

/**
 * The project's detection model: search_planner's single-pass information-optimal ROC
 * operating point (chi-squared ROC with `dof` degrees of freedom, prior probability `prior`
 * that a target is present, Eqs. 4.4, 4.30), tabulated over the ping's SNR [dB].
 * @throws std::invalid_argument for dof <= 0 or a prior outside (0, 1).
 */
std::shared_ptr<const DetectionModel> makeInformationOptimalDetectionModel(int dof = 4, double prior = 0.5);

}  // namespace tracking_planner
