<?xml version="1.0"?>
<package format="3">
  <name>world_sims</name>
  <version>0.1.0</version>
  <description>The simulated world's nodes that read a mission's configuration: the ROC search
    sensor and the seabed camera (search), the trial scenario and the acoustic channel
    (tracking), and the CNA range channel (survey). They stand in for the sea, the targets and
    the sensors, on the physics and config loaders of the planners' ROS-free cores; with real
    vehicles none of them runs.</description>
  <maintainer email="mrobot@example.org">mrobot developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>mrobot_msgs</depend>
  <depend>vehicle_sims</depend>
  <depend>search_planner</depend>
  <depend>tracking_planner</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
