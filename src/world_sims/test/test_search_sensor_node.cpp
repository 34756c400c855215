// Node I/O: search_sensor_node emits, for a waypoint list and odometry reaching each waypoint,
// the same looks as the batch harness's RocSensor with the same seed; truth markers match.
#include "search_planner/roc_sensor.h"
#include "search_planner/search_grid.h"

#include <gtest/gtest.h>
#include <mrobot_msgs/CellDetection.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <functional>
#include <limits>
#include <vector>

using namespace search_planner;

namespace {
std::vector<mrobot_msgs::CellDetection> g_det;
visualization_msgs::MarkerArray g_truth;
bool g_have_truth = false;

void onDet(const mrobot_msgs::CellDetection::ConstPtr& m) { g_det.push_back(*m); }
void onTruth(const visualization_msgs::MarkerArray::ConstPtr& m) {
  g_truth = *m;
  g_have_truth = true;
}

bool waitFor(const std::function<bool()>& cond, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (cond()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return cond();
}
}  // namespace

TEST(SearchSensorNode, LooksMatchBatchSensor) {
  ros::NodeHandle nh, pnh("~");
  int seed = 0;
  std::string env;
  pnh.param("seed", seed, 0);
  pnh.param<std::string>("env", env, "gradient");
  ros::Subscriber sd = nh.subscribe("/search/detections", 100, onDet);
  ros::Subscriber st = nh.subscribe("/search/truth", 1, onTruth);
  ros::Publisher wp = nh.advertise<mrobot_msgs::WaypointList>("/uuv1/waypoints", 1, true);
  ros::Publisher od = nh.advertise<nav_msgs::Odometry>("/uuv1/ground_truth/odom", 10);
  ASSERT_TRUE(waitFor([&] { return od.getNumSubscribers() > 0 && sd.getNumPublishers() > 0; }, 20.0));
  ASSERT_TRUE(waitFor([] { return g_have_truth; }, 10.0));

  const SearchGrid grid = makeSearchGrid(env);
  const auto truth = placeTargets(grid.cellCount(), static_cast<std::uint64_t>(seed), 0.5);
  int targets = 0;
  for (auto t : truth) targets += t;
  EXPECT_EQ(static_cast<int>(g_truth.markers.size()), targets);

  // Two segments, with a cell looked at twice in one of them.
  const std::vector<std::vector<int>> segments = {{0, 1, 2, 10, 1}, {9, 8, 0}};
  RocSensor batch(grid, truth, static_cast<std::uint64_t>(seed), 4.0, 0.5);
  std::vector<Look> expected;
  std::size_t received = 0;
  for (const auto& seg : segments) {
    mrobot_msgs::WaypointList list;
    list.vehicle = "uuv1";
    for (std::size_t i = 0; i < seg.size(); ++i) {
      mrobot_msgs::Waypoint w;
      w.index = static_cast<std::uint32_t>(i);
      w.position.x = grid.centreX(seg[i]);
      w.position.y = grid.centreY(seg[i]);
      w.position.z = -10.0;
      w.acceptance_radius_m = 3.0;
      list.waypoints.push_back(w);
    }
    wp.publish(list);
    ros::WallDuration(0.5).sleep();
    batch.beginSegment(seg);
    for (int c : seg) expected.push_back(batch.look(c));
    for (int c : seg) {
      nav_msgs::Odometry o;
      o.header.stamp = ros::Time::now();
      o.header.frame_id = "map";
      o.pose.pose.position.x = grid.centreX(c) + 2.0;  // inside 3 m (far from the others)
      o.pose.pose.position.y = grid.centreY(c);
      o.pose.pose.position.z = -10.0;
      o.pose.pose.orientation.w = 1.0;
      od.publish(o);
      ++received;
      ASSERT_TRUE(waitFor([&] { return g_det.size() >= received; }, 10.0)) << "look " << received;
    }
  }
  ASSERT_EQ(g_det.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(static_cast<int>(g_det[i].cell_index), expected[i].cell) << i;
    EXPECT_EQ(g_det[i].detected, expected[i].detected) << i;
    EXPECT_EQ(static_cast<int>(g_det[i].pass_count), expected[i].pass_count) << i;
    EXPECT_DOUBLE_EQ(g_det[i].p_d, expected[i].p_d) << i;
    EXPECT_DOUBLE_EQ(g_det[i].p_f, expected[i].p_f) << i;
    EXPECT_EQ(g_det[i].vehicle, "uuv1");
  }
  // Odometry far from the next waypoint produces nothing; NaN odometry is ignored.
  nav_msgs::Odometry far;
  far.pose.pose.position.x = std::numeric_limits<double>::quiet_NaN();
  od.publish(far);
  ros::WallDuration(0.3).sleep();
  ros::spinOnce();
  EXPECT_EQ(g_det.size(), expected.size());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_search_sensor_node");
  return RUN_ALL_TESTS();
}
