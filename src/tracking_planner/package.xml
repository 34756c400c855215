<?xml version="1.0"?>
<package format="3">
  <name>tracking_planner</name>
  <version>0.1.0</version>
  <description>Thesis ch. 5: 3-UUV / LBL tracking of an evasive target. ROS-free core (the
    particle filter, trilateration, PCRLB, TrackingMission engine, trial configuration, the
    information-optimal detection model over vehicle_sims' acoustics) and the tracking_trials
    batch runner. The collaborative Q-learning planner is a TrackingPlanner (planners.h).</description>
  <maintainer email="mrobot@example.org">mrobot developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roslib</depend>
  <depend>search_planner</depend>
  <depend>vehicle_sims</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>boost</depend>
  <build_depend>benchmark</build_depend>
  <test_depend>gtest</test_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>
