// Publishes /clock: sim time advances by ~step_s per tick, ticks are paced on wall time so
// that sim time runs at ~rate x real time. ~max_duration_s > 0 stops after that much sim time.
#include <cmath>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_clock");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  double step_s = 0.01, rate = 1.0, max_duration_s = 0.0, start_s = 0.0;
  pnh.param("step_s", step_s, step_s);
  pnh.param("rate", rate, rate);
  pnh.param("max_duration_s", max_duration_s, max_duration_s);
  pnh.param("start_s", start_s, start_s);
  if (!std::isfinite(step_s) || step_s <= 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~step_s must be > 0 (got " << step_s << ")");
    return 1;
  }
  if (!std::isfinite(rate) || rate <= 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~rate must be > 0 (got " << rate << ")");
    return 1;
  }
  if (!std::isfinite(max_duration_s) || max_duration_s < 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~max_duration_s must be >= 0 (got " << max_duration_s << ")");
    return 1;
  }
  if (!std::isfinite(start_s) || start_s < 0.0) {
    ROS_ERROR_STREAM("sim_clock_node: ~start_s must be >= 0 (got " << start_s << ")");
    return 1;
  }
  ros::Publisher pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ROS_INFO_STREAM("sim_clock_node: step " << step_s << " s, rate " << rate << "x real time");

  const double wall_period = step_s / rate;
  const ros::WallTime wall0 = ros::WallTime::now();
  long long ticks = 0;
  rosgraph_msgs::Clock clk;
  while (ros::ok()) {
    const double sim = start_s + static_cast<double>(ticks + 1) * step_s;  // never publish t = 0
    clk.clock = ros::Time(sim);
    pub.publish(clk);
    ++ticks;
    if (max_duration_s > 0.0 && sim - start_s >= max_duration_s - 1e-9) {
      ROS_INFO_STREAM("sim_clock_node: reached max_duration_s = " << max_duration_s);
      break;
    }
    // Absolute schedule: no drift accumulates from sleep jitter.
    const ros::WallTime next = wall0 + ros::WallDuration(static_cast<double>(ticks) * wall_period);
    const ros::WallTime now = ros::WallTime::now();
    if (next > now) (next - now).sleep();
  }
  return 0;
}
