#pragma once
/**
 * @file world_model.h  What the survey core shares with the simulated world, from vehicle_sims'
 * core: the target's water-plane footprint, the floating target and its environment, the UAV's
 * camera model and the parameter sources their loaders read.
 */
#include "mrobot/geometry.h"
#include "vehicle_sims/camera_model.h"
#include "vehicle_sims/floating_target.h"
#include "vehicle_sims/footprint.h"
#include "vehicle_sims/param_source.h"

namespace mrobot {

using vehicle_sims::CameraModel;
using vehicle_sims::distanceToBox;
using vehicle_sims::Environment;
using vehicle_sims::Footprint;
using vehicle_sims::HullPart;
using vehicle_sims::loadCameraModel;
using vehicle_sims::loadTargetModel;
using vehicle_sims::ParamSource;
using vehicle_sims::TargetModel;

}  // namespace mrobot
