#pragma once
/** @file geometry.h  The ENU geometry vocabulary of the survey core, from vehicle_sims' core. */
#include "vehicle_sims/angles.h"
#include "vehicle_sims/geometry.h"

namespace mrobot {

using vehicle_sims::allFinite;
using vehicle_sims::kPi;    // the one angle vocabulary (vehicle_sims/angles.h)
using vehicle_sims::Pose2;  // planar pose in `map` [m, rad]
using vehicle_sims::Pose3;  // vehicle pose [m, rad]
using vehicle_sims::rotate;
using vehicle_sims::Vec2;
using vehicle_sims::Vec3;
using vehicle_sims::wrapAngle;  // (-pi, pi] [rad]

}  // namespace mrobot
