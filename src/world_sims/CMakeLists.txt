cmake_minimum_required(VERSION 3.10)
project(world_sims)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The world's nodes that read a mission's own configuration (the search grid and targets, a
# tracking trial, the survey's ranging): they stand in for the sea, the targets and the
# sensors, and build on the planners' ROS-free cores for the physics and the config loaders
# they share with the batch worlds. Nothing here runs on a real vehicle.
find_package(catkin REQUIRED COMPONENTS cv_bridge geometry_msgs image_transport mrobot_msgs nav_msgs roscpp search_planner
  sensor_msgs std_msgs tf2 tf2_geometry_msgs tf2_ros tracking_planner vehicle_sims visualization_msgs)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# vehicle_sims' parameter reader is yaml-cpp in its headers: the nodes that include it link it
# themselves (a separate catkin build does not pass it on; scripts/build.sh's one project would)
find_package(yaml-cpp REQUIRED)

catkin_package(
  CATKIN_DEPENDS cv_bridge geometry_msgs image_transport mrobot_msgs nav_msgs roscpp search_planner sensor_msgs std_msgs
    tf2 tf2_geometry_msgs tf2_ros tracking_planner vehicle_sims visualization_msgs
)

set(WS_WARN -Wall -Wextra -Wpedantic -Werror)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# search: the ROC search sensor (sensor mode `roc`) and the seabed camera (sensor mode `camera`)
add_executable(search_sensor_node nodes/search_sensor_node.cpp src/ros/search_sensor.cpp)
target_compile_options(search_sensor_node PRIVATE ${WS_WARN})
target_link_libraries(search_sensor_node ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(search_sensor_node ${catkin_EXPORTED_TARGETS})

add_executable(camera_seabed_sim_node nodes/camera_seabed_sim_node.cpp src/ros/camera_seabed_sim.cpp)
target_compile_options(camera_seabed_sim_node PRIVATE ${WS_WARN})
target_link_libraries(camera_seabed_sim_node ${catkin_LIBRARIES} yaml-cpp ${OpenCV_LIBRARIES})
add_dependencies(camera_seabed_sim_node ${catkin_EXPORTED_TARGETS})

# tracking: the trial's scenario (start poses, the target's scripted legs, the mission start)
# and the simulated acoustic channel (TWTT ranges to the lead UUV's modem)
add_executable(tracking_scenario_node nodes/tracking_scenario_node.cpp)
target_compile_options(tracking_scenario_node PRIVATE ${WS_WARN})
target_link_libraries(tracking_scenario_node ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(tracking_scenario_node ${catkin_EXPORTED_TARGETS})

add_executable(acoustic_channel_node nodes/acoustic_channel_node.cpp src/ros/acoustic_channel_node.cpp)
target_compile_options(acoustic_channel_node PRIVATE ${WS_WARN})
target_link_libraries(acoustic_channel_node ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(acoustic_channel_node ${catkin_EXPORTED_TARGETS})

# survey: the CNA range channel (the world's side of the survey ranging), the same
# SurveyRangeChannel as mrobot's lockstep survey batch
add_executable(survey_range_channel_node nodes/survey_range_channel_node.cpp)
target_compile_options(survey_range_channel_node PRIVATE ${WS_WARN})
target_link_libraries(survey_range_channel_node ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(survey_range_channel_node ${catkin_EXPORTED_TARGETS})

install(TARGETS acoustic_channel_node camera_seabed_sim_node search_sensor_node survey_range_channel_node
  tracking_scenario_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_search_sensor_node test/search_sensor_node.test test/test_search_sensor_node.cpp)
  target_compile_options(test_search_sensor_node PRIVATE ${WS_WARN})
  target_link_libraries(test_search_sensor_node ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(test_search_sensor_node search_sensor_node ${catkin_EXPORTED_TARGETS})

  add_rostest_gtest(test_search_sensor_bad_config test/search_sensor_bad_config.test test/test_search_sensor_bad_config.cpp)
  target_compile_options(test_search_sensor_bad_config PRIVATE ${WS_WARN})
  target_compile_definitions(test_search_sensor_bad_config PRIVATE SEARCH_SENSOR_NODE_EXE="$<TARGET_FILE:search_sensor_node>")
  target_link_libraries(test_search_sensor_bad_config ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(test_search_sensor_bad_config search_sensor_node ${catkin_EXPORTED_TARGETS})

  # the seabed camera with the vehicle's AprilTag detector (search_planner) behind it
  add_rostest_gtest(test_apriltag_node_io test/apriltag_detector_node.test test/test_apriltag_node_io.cpp)
  target_compile_options(test_apriltag_node_io PRIVATE ${WS_WARN})
  target_link_libraries(test_apriltag_node_io ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(test_apriltag_node_io camera_seabed_sim_node ${catkin_EXPORTED_TARGETS})
  if(TARGET apriltag_detector_node)  # one CMake project (scripts/build.sh): build it first
    add_dependencies(test_apriltag_node_io apriltag_detector_node)
  endif()

  add_rostest_gtest(test_acoustic_channel_node test/acoustic_channel_node.test test/test_acoustic_channel_node.cpp)
  target_compile_options(test_acoustic_channel_node PRIVATE ${WS_WARN})
  target_link_libraries(test_acoustic_channel_node ${catkin_LIBRARIES} yaml-cpp)
  add_dependencies(test_acoustic_channel_node acoustic_channel_node ${catkin_EXPORTED_TARGETS})
endif()
