<?xml version="1.0"?>
<package format="3">
  <name>search_planner</name>
  <version>0.1.0</version>
  <description>Thesis ch. 4: optimised mutual-information payout for UUV search (ROC model, wait-time
    recursions, NLopt operating point), search planners (Q-learning, greedy, boustrophedon),
    the SearchMission engine, the ROC search sensor node and batch study tools.</description>
  <maintainer email="mrobot@example.org">mrobot developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>mrobot_msgs</depend>
  <depend>vehicle_sims</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>boost</depend>
  <depend>nlopt</depend>
  <depend>pcg-cpp</depend>
  <depend>yaml-cpp</depend>
  <!-- camera/apriltag sensor mode -->
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>sensor_msgs</depend>
  <depend>libopencv-dev</depend>
  <depend>apriltag</depend>
  <!-- bench/ (optional at build time: the benchmarks are built when it is found) -->
  <build_depend>benchmark</build_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <exec_depend>python3-matplotlib</exec_depend>
</package>
