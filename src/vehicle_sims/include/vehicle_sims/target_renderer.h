#pragma once
/** @file target_renderer.h  Synthetic nadir camera image of a floating target on water. */
#include <random>

#include <opencv2/core.hpp>

#include "vehicle_sims/camera_model.h"
#include "vehicle_sims/floating_target.h"

namespace vehicle_sims {

/** Colours (BGR) and noise of the synthetic scene. */
struct RenderConfig {
  cv::Scalar water_bgr{140, 95, 35};   ///< saturated blue-green water
  cv::Scalar deck_bgr{200, 200, 195};  ///< top surfaces
  cv::Scalar side_bgr{150, 150, 145};  ///< vertical hull sides
  double noise_sigma = 6.0;            ///< per-pixel Gaussian noise [grey levels]
};

/**
 * Render what the nadir camera at `cam` sees: each hull part of `target` is a box whose
 * silhouette (convex hull of its projected corners) is painted in side colour and its top
 * face in deck colour, over noisy water. Anti-aliased, sub-pixel edges.
 * @param rng seeded generator for the water noise (same seed -> same image)
 * @return 8-bit BGR image of camera.width_px x camera.height_px
 */
cv::Mat renderNadirImage(const CameraModel& camera, const Pose3& cam, const TargetModel& target, std::mt19937_64& rng,
                         const RenderConfig& cfg = RenderConfig());

}  // namespace vehicle_sims
