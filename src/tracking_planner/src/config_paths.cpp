#include "tracking_planner/config_paths.h"

#include <ros/package.h>

#include <filesystem>
#include <stdexcept>

namespace tracking_planner {

std::string defaultConfigDir() {
  const std::string pkg = ros::package::getPath("tracking_planner");
  if (pkg.empty())
    throw std::runtime_error(
        "package tracking_planner not found (is ROS_PACKAGE_PATH set? source devel/setup.bash or "
        "<prefix>/setup.bash), so the shipped trials cannot be located: name a trials file instead "
        "(--trials-file FILE, ~trials_file)");
  const std::filesystem::path dir = std::filesystem::path(pkg) / "config";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "trials.yaml", ec))
    throw std::runtime_error("no trials.yaml in " + dir.string() +
                             " (the shipped config/tracking of package tracking_planner): name a trials "
                             "file instead (--trials-file FILE, ~trials_file)");
  return dir.string();
}

}  // namespace tracking_planner
