<?xml version="1.0"?>
<package format="3">
  <name>vehicle_sims</name>
  <version>0.1.0</version>
  <description>Kinematic simulators of the mrobot vehicles (UUV with dead reckoning, USV, quadrotor UAV, scripted target), a ROS-free core library with a lockstep World harness, the survey's world (floating target, footprint, UAV camera model and renderer, parameter sources) and the underwater acoustics (sonar equation, detection-model interface, the tracking acoustic channel and the survey's CNA range channel), one ROS node per vehicle, the UAV camera simulator and a /clock publisher.</description>
  <maintainer email="mrobot@example.org">mrobot developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>mrobot_msgs</depend>
  <depend>xmlrpcpp</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>boost</depend>
  <depend>sensor_msgs</depend>
  <depend>image_transport</depend>
  <depend>cv_bridge</depend>
  <depend>pluginlib</depend>
  <depend>libopencv-dev</depend>

  <exec_depend>rosparam</exec_depend>

  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>roslib</test_depend>

  <export>
    <image_transport plugin="${prefix}/image_transport_plugins.xml"/>
  </export>
</package>
