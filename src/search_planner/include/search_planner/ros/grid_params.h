#pragma once
// The search grid of a camera node from its private parameters: ~nx, ~ny, ~cell_size_m,
// ~origin_x_m, ~origin_y_m, and the per-cell SNR as ~snr (a list, or one value for every cell)
// or ~snr_env (an environment name, default snr3).

#include <ros/ros.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "search_planner/search_grid.h"

namespace search_planner {

/// Throws std::invalid_argument naming the bad field (SearchGrid's validation).
inline std::unique_ptr<SearchGrid> loadSearchGrid(const ros::NodeHandle& pnh) {
  GridConfig g;
  pnh.param("nx", g.nx, g.nx);
  pnh.param("ny", g.ny, g.ny);
  pnh.param("cell_size_m", g.cell_size_m, g.cell_size_m);
  pnh.param("origin_x_m", g.origin_x_m, g.origin_x_m);
  pnh.param("origin_y_m", g.origin_y_m, g.origin_y_m);
  std::vector<double> snr;
  if (pnh.getParam("snr", snr)) {
    if (snr.size() == 1) snr.assign(static_cast<std::size_t>(std::max(0, g.nx * g.ny)), snr[0]);
  } else {
    std::string env;
    pnh.param<std::string>("snr_env", env, "snr3");
    snr = makeSnrMap(env, g);
  }
  return std::make_unique<SearchGrid>(g, snr);
}

}  // namespace search_planner
