// rostest: acoustic_channel_node publishes delivered range reports on /uuv1/ranges.
#include <gtest/gtest.h>
#include <mrobot_msgs/RangeMeasurement.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <set>
#include <vector>

namespace {

nav_msgs::Odometry odom(double x, double y, double vx) {
  nav_msgs::Odometry m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = "map";
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.w = 1.0;
  m.twist.twist.linear.x = vx;
  return m;
}

}  // namespace

TEST(AcousticChannelNode, PublishesDelayedRangesToTheLead) {
  ros::NodeHandle nh;
  std::vector<mrobot_msgs::RangeMeasurement> got;
  auto sub = nh.subscribe<mrobot_msgs::RangeMeasurement>(
      "/uuv1/ranges", 50, [&](const mrobot_msgs::RangeMeasurement::ConstPtr& m) { got.push_back(*m); });
  const std::vector<std::pair<double, double>> uuvs{{100, 700}, {100, 1300}, {900, 1000}};
  std::vector<ros::Publisher> pubs;
  for (int i = 0; i < 3; ++i)
    pubs.push_back(nh.advertise<nav_msgs::Odometry>("/uuv" + std::to_string(i + 1) + "/ground_truth/odom", 10));
  auto tpub = nh.advertise<nav_msgs::Odometry>("/target/ground_truth/odom", 10);
  ros::Publisher bad = nh.advertise<nav_msgs::Odometry>("/uuv2/ground_truth/odom", 10);
  const ros::Time t0 = ros::Time::now();
  ros::Rate r(20);
  while (ros::ok() && (ros::Time::now() - t0).toSec() < 20.0 && got.size() < 12) {
    for (int i = 0; i < 3; ++i) pubs[i].publish(odom(uuvs[i].first, uuvs[i].second, 0.0));
    tpub.publish(odom(500, 1000, 0.0));
    if (got.size() == 3) bad.publish(odom(std::nan(""), 0.0, 0.0));  // must be ignored
    ros::spinOnce();
    r.sleep();
  }
  ASSERT_GE(got.size(), 12u);
  std::set<std::string> sources;
  int echoes = 0;
  for (const auto& m : got) {
    sources.insert(m.source);
    EXPECT_EQ(m.receiver, "uuv1");
    EXPECT_DOUBLE_EQ(m.sigma_m, 1.0);
    // TWTT: reply = ping + 2 R / c; delivery after the reply (+ relay d / c for uuv2/uuv3).
    const double twtt = (m.reply_time - m.ping_time).toSec();
    const int i = m.source.back() - '1';
    const double true_range = std::hypot(uuvs[i].first - 500.0, uuvs[i].second - 1000.0);
    EXPECT_NEAR(twtt, 2.0 * true_range / 1500.0, 1e-3);
    if (m.source == "uuv1") {
      EXPECT_NEAR((m.header.stamp - m.reply_time).toSec(), 0.0, 1e-6);
    } else {
      const double d = std::hypot(uuvs[i].first - 100.0, uuvs[i].second - 700.0);
      EXPECT_NEAR((m.header.stamp - m.reply_time).toSec(), d / 1500.0, 1e-3);
    }
    if (m.detected && !m.false_alarm) {
      ++echoes;
      EXPECT_NEAR(m.range_m, true_range, 6.0);
    }
  }
  EXPECT_EQ(sources.size(), 3u);
  EXPECT_GE(echoes, 10);  // P(echo) ~ 1 at 400-500 m, NL 55 dB
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_acoustic_channel_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
