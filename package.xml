<?xml version="1.0"?>
<!--
  Workspace manifest of mrobot. This file is NOT a catkin package: catkin crawls only
  src/, where the five packages live. It names every Debian package the workspace needs
  to build, test and run its missions; scripts/setup.sh reads the <debian_depend> entries
  below and installs whatever is missing. Add a dependency here and nowhere else.
-->
<package format="3">
  <name>mrobot_workspace</name>
  <version>0.1.0</version>
  <description>mrobot: autonomous mission planning and collaboration between marine robots
    (UAV, USV, UUV), a ROS 1 reimplementation of Lindsay (2020).</description>
  <maintainer email="mrobot@example.org">mrobot developers</maintainer>
  <license>BSD</license>

  <export>
    <!-- ROS 1 (Debian bookworm's own packages, ROS 1.15 era) -->
    <debian_depend>catkin</debian_depend>
    <debian_depend>ros-core-dev</debian_depend>
    <debian_depend>libroscpp-dev</debian_depend>
    <debian_depend>python3-rospy</debian_depend>
    <debian_depend>python3-roslaunch</debian_depend>
    <debian_depend>python3-rostest</debian_depend>
    <debian_depend>librostest-dev</debian_depend>
    <debian_depend>librosbag-dev</debian_depend>
    <debian_depend>python3-rosbag</debian_depend>
    <debian_depend>rosbash</debian_depend>
    <debian_depend>python3-rospkg</debian_depend>
    <debian_depend>python3-roslib</debian_depend>
    <debian_depend>python3-rosnode</debian_depend>
    <debian_depend>libtf2-ros-dev</debian_depend>
    <debian_depend>libtf2-eigen-dev</debian_depend>
    <debian_depend>libtf2-geometry-msgs-dev</debian_depend>
    <debian_depend>ros-message-generation</debian_depend>
    <debian_depend>ros-message-runtime</debian_depend>
    <debian_depend>ros-std-msgs</debian_depend>
    <debian_depend>ros-geometry-msgs</debian_depend>
    <debian_depend>ros-nav-msgs</debian_depend>
    <debian_depend>ros-visualization-msgs</debian_depend>
    <debian_depend>ros-sensor-msgs</debian_depend>
    <debian_depend>ros-diagnostic-msgs</debian_depend>
    <debian_depend>ros-actionlib-msgs</debian_depend>
    <!-- Python message modules are separate packages from the C++/message-definition ones -->
    <debian_depend>python3-std-msgs</debian_depend>
    <debian_depend>python3-rosgraph-msgs</debian_depend>
    <debian_depend>python3-geometry-msgs</debian_depend>
    <debian_depend>python3-nav-msgs</debian_depend>
    <debian_depend>python3-tf2-msgs</debian_depend>
    <debian_depend>python3-sensor-msgs</debian_depend>
    <debian_depend>python3-visualization-msgs</debian_depend>
    <debian_depend>python3-diagnostic-msgs</debian_depend>
    <debian_depend>python3-actionlib</debian_depend>
    <debian_depend>libactionlib-dev</debian_depend>
    <debian_depend>libdiagnostic-updater-dev</debian_depend>
    <debian_depend>tf2-tools</debian_depend>
    <debian_depend>libcv-bridge-dev</debian_depend>
    <debian_depend>libimage-transport-dev</debian_depend>
    <debian_depend>pluginlib-dev</debian_depend>
    <debian_depend>rviz</debian_depend>
    <debian_depend>python3-catkin-pkg</debian_depend>
    <debian_depend>python3-empy</debian_depend>
    <debian_depend>catkin-lint</debian_depend>
    <!-- catkin_lint checks system dependencies against a rosdep database (rosdep/) -->
    <debian_depend>python3-rosdep2</debian_depend>
    <!-- libraries -->
    <debian_depend>libeigen3-dev</debian_depend>
    <debian_depend>libnlopt-cxx-dev</debian_depend>
    <debian_depend>libapriltag-dev</debian_depend>
    <debian_depend>libopencv-dev</debian_depend>
    <debian_depend>libboost-all-dev</debian_depend>
    <debian_depend>libyaml-cpp-dev</debian_depend>
    <debian_depend>libpcg-cpp-dev</debian_depend>
    <debian_depend>libgtest-dev</debian_depend>
    <debian_depend>libgmock-dev</debian_depend>
    <debian_depend>libbenchmark-dev</debian_depend>
    <!-- build tools -->
    <debian_depend>build-essential</debian_depend>
    <debian_depend>cmake</debian_depend>
    <debian_depend>git</debian_depend>
    <debian_depend>catkin-tools</debian_depend>
    <debian_depend>ccache</debian_depend>
    <debian_depend>clang-format</debian_depend>
    <debian_depend>clang-tidy</debian_depend>
    <debian_depend>clang</debian_depend>
    <debian_depend>libclang-rt-14-dev</debian_depend>
    <debian_depend>parallel</debian_depend>
    <!-- results: plots, headless rviz snapshots -->
    <debian_depend>python3-numpy</debian_depend>
    <debian_depend>python3-yaml</debian_depend>
    <debian_depend>python3</debian_depend>
    <debian_depend>python3-matplotlib</debian_depend>
    <debian_depend>xvfb</debian_depend>
    <debian_depend>xauth</debian_depend>
    <debian_depend>imagemagick</debian_depend>
  </export>
</package>
