// Config validation: search_sensor_node given a bad ~env never advertises its outputs (it
// logs the error naming the parameter and shuts down instead of running with bad state).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>
#include <vector>

TEST(SearchSensorBadConfig, RejectsBadEnvironment)
{
  ros::NodeHandle nh;
  // The node has time to start and fail; poll the master's topic list meanwhile.
  bool advertised = false;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(6.0);
  while (ros::WallTime::now() < end)
  {
    ros::master::V_TopicInfo topics;
    ASSERT_TRUE(ros::master::getTopics(topics));
    for (const auto& t : topics)
      advertised = advertised || t.name == "/search/detections" || t.name == "/search/truth";
    ros::WallDuration(0.2).sleep();
  }
  EXPECT_FALSE(advertised);
  // The node is gone: its name is no longer registered with the master.
  std::vector<std::string> nodes;
  ASSERT_TRUE(ros::master::getNodes(nodes));
  for (const auto& n : nodes)
    EXPECT_NE(n, "/search_sensor_bad");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_search_sensor_bad_config");
  return RUN_ALL_TESTS();
}
