<?xml version="1.0"?>
<package format="3">
  <name>mrobot</name>
  <version>0.1.0</version>
  <description>mRobot: the mission planner hosted on the USV (thesis ch. 3-5). Survey mission: initial UAV survey, OpenCV target footprint, UAV photogrammetry spiral, UUV boustrophedon, adaptive CNA heading planner (Algorithm 1), and the survey_study batch tool. What runs on the vehicles; the simulated world is in vehicle_sims and the planner packages. A ROS-free core library (mrobot_core) and one node (mrobot_node) that selects the mission by ~mission.</description>
  <maintainer email="mrobot@example.org">mrobot developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>mrobot_msgs</depend>
  <depend>vehicle_sims</depend>
  <depend>search_planner</depend>
  <depend>tracking_planner</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>actionlib</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_updater</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <depend>boost</depend>

  <!-- launch/ and test/ (this package's) start the simulated world's nodes -->
  <exec_depend>world_sims</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
