/**
 * Node I/O rostest for the camera search sensor: drives camera_seabed_sim_node with a waypoint
 * list and odometry, and checks the mrobot_msgs/CellDetection that apriltag_detector_node
 * publishes for each look (cell identity from the pose at the image stamp, decision, pass count,
 * SNR and the calibrated operating point). Target cells and SNRs come from the .test file.
 */
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include <mrobot_msgs/CellDetection.h>
#include <mrobot_msgs/WaypointList.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

namespace {
class CameraModeIo : public ::testing::Test {
 protected:
  void SetUp() override {
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("/uuv1/odom", 10);                // navigation: the detector
    truth_pub_ = nh_.advertise<nav_msgs::Odometry>("/uuv1/ground_truth/odom", 10);  // truth: the camera sim
    wp_pub_ = nh_.advertise<mrobot_msgs::WaypointList>("/uuv1/waypoints", 1, true);
    det_sub_ = nh_.subscribe("/search/detections", 50, &CameraModeIo::onDetection, this);
    img_sub_ = nh_.subscribe("/uuv1/camera/image_raw", 10, &CameraModeIo::onImage, this);
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && ros::WallTime::now() < until &&
           (odom_pub_.getNumSubscribers() < 1 || truth_pub_.getNumSubscribers() < 1 ||
            wp_pub_.getNumSubscribers() < 1 || det_sub_.getNumPublishers() < 1)) {
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
  }

  void onDetection(const mrobot_msgs::CellDetection& d) { detections_.push_back(d); }
  void onImage(const sensor_msgs::Image& im) { images_.push_back(im); }

  void sendOdom(double x, double y, double z) {
    nav_msgs::Odometry o;
    o.header.stamp = ros::Time::now();
    o.header.frame_id = "map";
    o.child_frame_id = "uuv1/base_link";
    o.pose.pose.position.x = x;
    o.pose.pose.position.y = y;
    o.pose.pose.position.z = z;
    o.pose.pose.orientation.w = 1.0;
    odom_pub_.publish(o);
    truth_pub_.publish(o);  // no navigation error in this test
  }

  /** Fly through the centres of `cells` of the 4 x 2 grid (40 m cells), 10 odom messages per leg. */
  void flyThrough(const std::vector<int>& cells) {
    mrobot_msgs::WaypointList list;
    list.header.stamp = ros::Time::now();
    list.header.frame_id = "map";
    list.vehicle = "uuv1";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      mrobot_msgs::Waypoint w;
      w.vehicle = "uuv1";
      w.index = static_cast<std::uint32_t>(i);
      w.position.x = (cells[i] % 4 + 0.5) * 40.0;
      w.position.y = (cells[i] / 4 + 0.5) * 40.0;
      w.position.z = -10.0;
      w.acceptance_radius_m = 2.0;
      list.waypoints.push_back(w);
    }
    wp_pub_.publish(list);
    ros::WallDuration(0.5).sleep();
    ros::spinOnce();
    double x = 0.0, y = 0.0;
    for (const auto& w : list.waypoints) {
      for (int k = 1; k <= 10; ++k) {
        sendOdom(x + (w.position.x - x) * k / 10.0, y + (w.position.y - y) * k / 10.0, -10.0);
        ros::WallDuration(0.05).sleep();
        ros::spinOnce();
      }
      x = w.position.x;
      y = w.position.y;
    }
  }

  void waitForDetections(std::size_t n) {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(15.0);
    while (ros::ok() && detections_.size() < n && ros::WallTime::now() < until) {
      sendOdom(last_x_, last_y_, -10.0);  // keep poses flowing so the detector can match stamps
      ros::spinOnce();
      ros::WallDuration(0.05).sleep();
    }
  }

  ros::NodeHandle nh_;
  ros::Publisher odom_pub_, truth_pub_, wp_pub_;
  ros::Subscriber det_sub_, img_sub_;
  std::vector<mrobot_msgs::CellDetection> detections_;
  std::vector<sensor_msgs::Image> images_;
  double last_x_ = 0.0, last_y_ = 0.0;
};
}  // namespace

TEST_F(CameraModeIo, OneDetectionPerLookWithCellIdentityAndDecision) {
  ASSERT_GE(odom_pub_.getNumSubscribers(), 1U) << "the detector must subscribe /uuv1/odom";
  ASSERT_GE(truth_pub_.getNumSubscribers(), 1U) << "the camera sim must subscribe /uuv1/ground_truth/odom";
  // Targets (from the .test file) are in cells 1 and 6; SNR 3 everywhere except cell 5 (SNR 0).
  const std::vector<int> cells = {0, 1, 2, 6, 5, 1};
  last_x_ = (1 % 4 + 0.5) * 40.0;
  last_y_ = (1 / 4 + 0.5) * 40.0;
  flyThrough(cells);
  waitForDetections(cells.size());
  ASSERT_EQ(detections_.size(), cells.size());
  std::map<int, int> passes;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto& d = detections_[i];
    const int c = cells[i];
    EXPECT_EQ(d.vehicle, "uuv1");
    EXPECT_EQ(d.header.frame_id, "map");
    EXPECT_EQ(static_cast<int>(d.cell_index), c) << "look " << i;
    EXPECT_EQ(static_cast<int>(d.ix), c % 4);
    EXPECT_EQ(static_cast<int>(d.iy), c / 4);
    EXPECT_EQ(static_cast<int>(d.pass_count), ++passes[c]);
    const bool target = (c == 1 || c == 6);
    if (c == 5) {
      EXPECT_FALSE(d.detected) << "SNR 0 image carries no tag information";
      EXPECT_DOUBLE_EQ(d.snr, 0.0);
    } else {
      EXPECT_EQ(d.detected, target) << "look " << i << " at cell " << c;
      EXPECT_DOUBLE_EQ(d.snr, 3.0);
      EXPECT_GT(d.p_d, 0.9);
      EXPECT_LT(d.p_f, 0.05);
    }
  }
  ASSERT_EQ(images_.size(), cells.size());
  EXPECT_EQ(images_[0].encoding, "mono8");
  EXPECT_EQ(images_[0].header.frame_id, "uuv1/camera_optical");
  EXPECT_EQ(images_[0].header.stamp, detections_[0].header.stamp);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "apriltag_node_io_test");
  return RUN_ALL_TESTS();
}
