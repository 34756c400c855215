#pragma once
/** @file footprint_extractor.h  Target footprint from a nadir UAV image (OpenCV). */
#include <opencv2/core.hpp>

#include "mrobot/world_model.h"

namespace mrobot {

/**
 * Segments the target against water (low saturation and bright = hull), takes the outer
 * contours of all blobs above `min_area_px`, their convex hull's minimum-area rectangle,
 * and maps its corners onto the deck plane z = deck_height_m with the camera model and the
 * UAV pose. The long side becomes c0->c1.
 */
class FootprintExtractor {
 public:
  struct Config {
    int max_saturation = 90;    ///< HSV S below this: hull (0-255)
    int min_value = 60;         ///< HSV V above this: hull (0-255)
    double min_area_px = 50.0;  ///< ignore blobs smaller than this [px^2]
    int border_margin_px = 2;   ///< a blob touching this band means the target is cut off
    int open_kernel_px = 3;     ///< morphological opening against noise
  };

  FootprintExtractor() = default;
  explicit FootprintExtractor(const Config& cfg) : cfg_(cfg) {}

  /** Binary hull mask (255 = target) of a BGR8 image. */
  cv::Mat segment(const cv::Mat& bgr) const;

  /**
   * Extract the footprint [m, `map`].
   * @param bgr 8-bit BGR image from the camera at pose `cam`
   * @param deck_height_m [m] height of the plane the outline is mapped onto (target freeboard)
   * @throws std::runtime_error if no target is visible or it touches the image border;
   *         std::invalid_argument on a bad image type or a degenerate footprint.
   */
  Footprint extract(const cv::Mat& bgr, const CameraModel& camera, const Pose3& cam, double deck_height_m) const;

 private:
  Config cfg_;
};

}  // namespace mrobot
