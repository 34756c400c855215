cmake_minimum_required(VERSION 3.10)
project(vehicle_sims)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  cv_bridge diagnostic_updater geometry_msgs image_transport mrobot_msgs nav_msgs pluginlib roscpp rosgraph_msgs
  sensor_msgs std_msgs tf2 tf2_geometry_msgs tf2_msgs tf2_ros xmlrpcpp)
find_package(Eigen3 REQUIRED)
# include/vehicle_sims/cli.h, the command-line helper of every mrobot tool (header-only)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS cv_bridge diagnostic_updater geometry_msgs image_transport mrobot_msgs nav_msgs roscpp rosgraph_msgs sensor_msgs
    std_msgs tf2 tf2_geometry_msgs tf2_msgs tf2_ros xmlrpcpp
  DEPENDS EIGEN3 OpenCV
)

set(VS_WARNINGS -Wall -Wextra -Wpedantic -Werror)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core (no roscpp): the vehicle models and the lockstep World, the survey's world
# (floating target, its footprint, the UAV camera model and its renderer, the parameter
# sources their loaders read) and the underwater acoustics (sonar equation, the detection-model
# interface, the tracking trials' acoustic channel and the survey's CNA range channel), shared
# by the world's nodes and batch worlds and by the planners' predictions.
add_library(${PROJECT_NAME}_core
  src/acoustic_channel.cpp
  src/acoustics.cpp
  src/camera_model.cpp
  src/config.cpp
  src/dead_reckoning.cpp
  src/detection_model.cpp
  src/floating_target.cpp
  src/footprint.cpp
  src/param_source.cpp
  src/survey_range_channel.cpp
  src/target_renderer.cpp
  src/target_vehicle.cpp
  src/uav.cpp
  src/unicycle.cpp
  src/usv.cpp
  src/uuv.cpp
  src/vehicle.cpp
  src/waypoint_validation.cpp
  src/world.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${VS_WARNINGS})
target_link_libraries(${PROJECT_NAME}_core ${OpenCV_LIBRARIES} yaml-cpp)
set_target_properties(${PROJECT_NAME}_core PROPERTIES POSITION_INDEPENDENT_CODE ON)


# ROS glue (parameter loading, message conversion, the node classes). Exported for its public
# headers include/vehicle_sims/ros/ (the parameter tree as YAML for the config loaders, the world's types <-> messages), which
# mrobot's ROS layer shares; src/ros/*.h stay private.
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/param_loader.cpp
  src/ros/param_tree.cpp
  src/ros/uav_camera_sim.cpp
  src/ros/vehicle_sim_ros.cpp
)
target_include_directories(${PROJECT_NAME}_ros PRIVATE src)
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${VS_WARNINGS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

# The `compressed` image_transport plugin pair (JPEG/PNG, wire-compatible with
# compressed_image_transport, which Debian does not ship): loaded by pluginlib in every node that
# publishes or subscribes images through image_transport (image_transport_plugins.xml).
add_library(${PROJECT_NAME}_image_transport_plugins src/ros/compressed_image_transport.cpp)
target_include_directories(${PROJECT_NAME}_image_transport_plugins SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(${PROJECT_NAME}_image_transport_plugins PRIVATE ${VS_WARNINGS})
target_link_libraries(${PROJECT_NAME}_image_transport_plugins ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})

add_executable(list_transports nodes/list_transports.cpp)  # image_transport's tool, not in Debian
target_compile_options(list_transports PRIVATE ${VS_WARNINGS})
target_link_libraries(list_transports ${catkin_LIBRARIES})

add_executable(vehicle_sim_node nodes/vehicle_sim_node.cpp)
target_include_directories(vehicle_sim_node PRIVATE src)
target_compile_options(vehicle_sim_node PRIVATE ${VS_WARNINGS})
target_link_libraries(vehicle_sim_node ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})

# the UAV's nadir camera over the floating target (the survey's world)
add_executable(uav_camera_sim_node nodes/uav_camera_sim_node.cpp)
target_include_directories(uav_camera_sim_node PRIVATE src)
target_compile_options(uav_camera_sim_node PRIVATE ${VS_WARNINGS})
target_link_libraries(uav_camera_sim_node ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})

add_executable(sim_clock_node nodes/sim_clock_node.cpp)
target_compile_options(sim_clock_node PRIVATE ${VS_WARNINGS})
target_link_libraries(sim_clock_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
add_dependencies(sim_clock_node ${catkin_EXPORTED_TARGETS})

add_executable(sim_benchmark bench/sim_benchmark.cpp)
target_compile_options(sim_benchmark PRIVATE ${VS_WARNINGS})
target_link_libraries(sim_benchmark ${PROJECT_NAME}_core)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_image_transport_plugins ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS list_transports sim_benchmark sim_clock_node uav_camera_sim_node vehicle_sim_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES image_transport_plugins.xml
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_core_models
    test/test_acoustics.cpp
    test/test_config.cpp
    test/test_dead_reckoning.cpp
    test/test_kinematics.cpp
    test/test_survey_world.cpp
    test/test_target.cpp
    test/test_world.cpp
    test/test_main.cpp)
  target_compile_options(test_core_models PRIVATE ${VS_WARNINGS})
  target_link_libraries(test_core_models ${PROJECT_NAME}_core)


  catkin_add_gtest(test_cli test/test_cli.cpp test/test_main.cpp)
  target_compile_options(test_cli PRIVATE ${VS_WARNINGS})
  target_link_libraries(test_cli Boost::program_options)

  catkin_add_gtest(test_param_loader test/test_param_loader.cpp test/test_main.cpp)
  target_include_directories(test_param_loader PRIVATE src)
  target_compile_options(test_param_loader PRIVATE ${VS_WARNINGS})
  target_link_libraries(test_param_loader ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})

  add_rostest(test/uuv_waypoint.test)
  add_rostest(test/sim_clock_rate.test)
  add_rostest(test/config_validation.test)
  add_rostest(test/usv_heading.test)
  add_rostest(test/sim_restart.test)
  add_rostest(test/sim_clock_lag.test)
  add_rostest(test/sim_held_clock.test)

  # the compressed transport: JPEG and PNG round trips through image_transport
  add_rostest_gtest(test_compressed_transport test/compressed_transport.test test/test_compressed_transport.cpp)
  target_include_directories(test_compressed_transport SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_options(test_compressed_transport PRIVATE ${VS_WARNINGS})
  target_link_libraries(test_compressed_transport ${PROJECT_NAME}_image_transport_plugins ${catkin_LIBRARIES}
    ${OpenCV_LIBRARIES})
endif()

# libFuzzer harnesses (scripts/fuzz.sh): only in the clang sanitizer build space (-DMROBOT_FUZZ=ON).
if(MROBOT_FUZZ)
  #catkin_lint: skip  (harnesses of the sanitizer build space only: never installed)
  foreach(h fuzz_waypoint_msgs fuzz_node_config)
    add_executable(${h} test/fuzz/${h}.cpp)
    target_include_directories(${h} PRIVATE src test/fuzz)
    target_compile_options(${h} PRIVATE ${VS_WARNINGS} -fsanitize=fuzzer)
    target_link_libraries(${h} ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES} yaml-cpp -fsanitize=fuzzer)
  endforeach()
endif()
