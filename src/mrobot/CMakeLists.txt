cmake_minimum_required(VERSION 3.10)
project(mrobot)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

#catkin_lint: ignore_once literal_project_name  (mrobot_msgs is another package)
find_package(catkin REQUIRED COMPONENTS
  actionlib cv_bridge diagnostic_updater geometry_msgs image_transport mrobot_msgs nav_msgs roscpp roslib search_planner
  sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros tracking_planner vehicle_sims visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(yaml-cpp REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)

#catkin_lint: ignore_once literal_project_name  (mrobot_msgs is another package)
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib cv_bridge diagnostic_updater geometry_msgs image_transport mrobot_msgs nav_msgs roscpp roslib
    search_planner sensor_msgs std_msgs std_srvs tf2 tf2_geometry_msgs tf2_ros tracking_planner vehicle_sims
    visualization_msgs
  DEPENDS EIGEN3 OpenCV
)

set(MROBOT_WARNINGS -Wall -Wextra -Wpedantic -Werror)
# The workspace's launch files, configs and rviz layouts (top-level launch/, config/, rviz/)
# belong to this package: launch, config and rviz here are symlinks to them, so that
# `roslaunch mrobot survey.launch` and $(find mrobot)/config work in the devel space, and
# they are installed into share/mrobot, where the launch files' $(dirname)/../config finds
# them the same way. Tools find them at run time (ros::package::getPath), never by a
# compiled-in path.
# (the symlinks' targets: install(DIRECTORY) would copy a symlink as a symlink)
foreach(dir launch config rviz)
  get_filename_component(real_dir "${CMAKE_CURRENT_SOURCE_DIR}/${dir}" REALPATH)
  #catkin_lint: ignore_once external_directory  (the symlink's target, the workspace's folder)
  install(DIRECTORY ${real_dir}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir})
endforeach()
# the tests read the source tree's configs (tests are never installed)
get_filename_component(MROBOT_TEST_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/config/survey" REALPATH)
include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# vehicle_sims' ROS-free core (its kinematic models) for the lockstep
# harness: by target when built in the same workspace, else the installed libraries.
# Its ROS glue (the parameter tree as YAML, the world's types <-> messages) for the ROS layer, likewise.
if(TARGET vehicle_sims_core)
  set(VEHICLE_SIMS_CORE vehicle_sims_core)
  set(VEHICLE_SIMS_ROS vehicle_sims_ros)
else()
  find_library(VEHICLE_SIMS_CORE_LIB vehicle_sims_core PATHS ${vehicle_sims_LIBRARY_DIRS} ${CATKIN_DEVEL_PREFIX}/lib)
  find_library(VEHICLE_SIMS_ROS_LIB vehicle_sims_ros PATHS ${vehicle_sims_LIBRARY_DIRS} ${CATKIN_DEVEL_PREFIX}/lib)
  set(VEHICLE_SIMS_CORE ${VEHICLE_SIMS_CORE_LIB})
  set(VEHICLE_SIMS_ROS ${VEHICLE_SIMS_ROS_LIB})
endif()

# --- ROS-free core (no roscpp): planners, CNA, footprint extraction, mission engine ---
# (the target, its footprint, the camera model and the parameter sources: vehicle_sims' core)
add_library(${PROJECT_NAME}_core
  src/boustrophedon_planner.cpp
  src/cna_error_model.cpp
  src/cna_model_comparison.cpp
  src/cna_planner.cpp
  src/footprint_extractor.cpp
  src/survey_config.cpp
  src/survey_mission.cpp
  src/uav_spiral_planner.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${MROBOT_WARNINGS})
target_link_libraries(${PROJECT_NAME}_core ${VEHICLE_SIMS_CORE} ${OpenCV_LIBRARIES} yaml-cpp)
set_target_properties(${PROJECT_NAME}_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Lockstep batch harness (ROS-free: mrobot_core + vehicle_sims_core).
add_library(${PROJECT_NAME}_batch src/survey_batch.cpp src/survey_batch_config.cpp)
target_compile_options(${PROJECT_NAME}_batch PRIVATE ${MROBOT_WARNINGS})
target_link_libraries(${PROJECT_NAME}_batch ${PROJECT_NAME}_core ${VEHICLE_SIMS_CORE} ${tracking_planner_LIBRARIES})

# --- ROS layer: survey mission ---
add_library(${PROJECT_NAME}_ros
  src/ros/conversions.cpp
  src/ros/map_frame_odometry.cpp
  src/ros/mission_control.cpp
  src/ros/mission_diagnostics.cpp
  src/ros/mission_factory.cpp
  src/ros/mission_ros.cpp
  src/ros/survey_markers.cpp
  src/ros/survey_mission_ros.cpp
)
target_compile_options(${PROJECT_NAME}_ros PRIVATE ${MROBOT_WARNINGS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${VEHICLE_SIMS_ROS} ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

# --- search/tracking missions ---
# The search mission (thesis ch. 4) drives search_planner::SearchMission; the tracking mission
# (ch. 5) drives tracking_planner's tracker and collaborative planner. Both are registered in
# src/ros/mission_factory.cpp.
target_sources(${PROJECT_NAME}_ros PRIVATE
  src/ros/search_params.cpp
  src/ros/search_mission_ros.cpp
  src/ros/tracking_mission_ros.cpp)
# bash: found by rosrun/roslaunch in the package folder; installed as a plain program
install(PROGRAMS scripts/record_mission DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/mission_control DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  # rostest node of test/search_*.test (end-to-end search missions, ROS vs batch)
  catkin_add_executable_with_gtest(search_mission_check test/search_mission_check.cpp EXCLUDE_FROM_ALL)
  if(TARGET search_mission_check)
    target_compile_options(search_mission_check PRIVATE ${MROBOT_WARNINGS})
    target_link_libraries(search_mission_check ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
    add_dependencies(tests search_mission_check)
  endif()
endif()
# --- end search/tracking missions ---

add_executable(${PROJECT_NAME}_node nodes/mrobot_node.cpp)
target_compile_options(${PROJECT_NAME}_node PRIVATE ${MROBOT_WARNINGS})
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})

# --- CLIs ---
add_executable(survey_study tools/survey_study.cpp)
target_compile_options(survey_study PRIVATE ${MROBOT_WARNINGS})
target_link_libraries(survey_study ${PROJECT_NAME}_batch ${PROJECT_NAME}_core ${roslib_LIBRARIES} Boost::program_options Threads::Threads)

install(TARGETS ${PROJECT_NAME}_batch ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_node survey_study
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/survey_report.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS test/survey_mission_check.py test/mission_control_check.py test/survey_config_check.py
  test/effective_config_check.py test/tracking_ros_batch_check.py test/tracking_forged_ping_check.py
  test/search_bad_messages_inject.py test/survey_rates_check.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Preloaded by scripts/env.sh when ROS is bound to loopback: keeps the XML-RPC servers of
# every node off the LAN (ROS 1 binds them to all interfaces whatever ROS_IP says).
add_library(${PROJECT_NAME}_loopback_only SHARED tools/loopback_only.c)
target_compile_options(${PROJECT_NAME}_loopback_only PRIVATE -Wall -Wextra -Werror)
target_link_libraries(${PROJECT_NAME}_loopback_only ${CMAKE_DL_LIBS})
install(TARGETS ${PROJECT_NAME}_loopback_only LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

# Runs roslaunch/rostest as a child subreaper (scripts/env.sh mrobot_guarded): no process of a
# launch outlives its launcher, even when the launcher is killed with SIGKILL.
add_executable(${PROJECT_NAME}_launch_guard tools/launch_guard.c)
target_compile_options(${PROJECT_NAME}_launch_guard PRIVATE -Wall -Wextra -Wpedantic -Werror)
install(TARGETS ${PROJECT_NAME}_launch_guard RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_${PROJECT_NAME}_core
    test/test_footprint_extractor.cpp
    test/test_planners.cpp
    test/test_cna.cpp
    test/test_main.cpp)
  target_compile_options(test_${PROJECT_NAME}_core PRIVATE ${MROBOT_WARNINGS})
  # test/footprint_compare.h, the footprint comparison vehicle_sims' tests use too
  #catkin_lint: ignore_once external_directory  (a test-only header of vehicle_sims' source tree; tests are never installed)
  target_include_directories(test_${PROJECT_NAME}_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test)
  target_link_libraries(test_${PROJECT_NAME}_core ${PROJECT_NAME}_core)

  catkin_add_gtest(test_survey_mission test/test_survey_mission.cpp test/test_main.cpp)
  target_compile_options(test_survey_mission PRIVATE ${MROBOT_WARNINGS})
  target_link_libraries(test_survey_mission ${PROJECT_NAME}_batch ${PROJECT_NAME}_core)
  target_compile_definitions(test_survey_mission PRIVATE MROBOT_CONFIG_DIR="${MROBOT_TEST_CONFIG_DIR}")

  catkin_add_gtest(test_survey_study test/test_survey_study.cpp test/test_main.cpp)
  target_compile_options(test_survey_study PRIVATE ${MROBOT_WARNINGS})
  #catkin_lint: ignore_once external_directory  (vehicle_sims' test/cli_run.h, the CLI runner of every package's tests; tests are never installed)
  target_include_directories(test_survey_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test)
  target_compile_definitions(test_survey_study PRIVATE MROBOT_CONFIG_DIR="${MROBOT_TEST_CONFIG_DIR}"
                             SURVEY_STUDY_BIN="$<TARGET_FILE:survey_study>")
  add_dependencies(test_survey_study survey_study)

  # test/survey_mission.test (top level) runs through the workspace CTest (CMakeLists.txt at the root)
  add_rostest(test/survey_config_validation.test)
  add_rostest(test/diagnostics.test)
  # the effective search and tracking configs on the parameter server
  add_rostest(test/effective_config.test)
endif()

# libFuzzer harnesses (scripts/fuzz.sh): only in the clang sanitizer build space (-DMROBOT_FUZZ=ON).
if(MROBOT_FUZZ)
  # the harnesses set ROS_PACKAGE_PATH to the workspace's src folder (test/fuzz/fuzz_cli_common.h)
  get_filename_component(MROBOT_FUZZ_PACKAGE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/.." REALPATH)
  #catkin_lint: skip  (harnesses of the sanitizer build space only: never installed)
  add_executable(fuzz_survey_config test/fuzz/fuzz_survey_config.cpp)
  target_compile_options(fuzz_survey_config PRIVATE ${MROBOT_WARNINGS} -fsanitize=fuzzer)
  target_link_libraries(fuzz_survey_config ${PROJECT_NAME}_core -fsanitize=fuzzer)
  # the CLI's real main(), renamed (test/fuzz/cli/survey_study.cpp), called in-process with --check-args
  add_executable(fuzz_cli_survey_study test/fuzz/fuzz_cli_survey_study.cpp test/fuzz/cli/survey_study.cpp)
  target_include_directories(fuzz_cli_survey_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test/fuzz)
  target_compile_options(fuzz_cli_survey_study PRIVATE ${MROBOT_WARNINGS} -fsanitize=fuzzer)
  target_compile_definitions(fuzz_cli_survey_study PRIVATE MROBOT_FUZZ_PACKAGE_PATH="${MROBOT_FUZZ_PACKAGE_PATH}" MROBOT_CONFIG_DIR="${MROBOT_TEST_CONFIG_DIR}")
  target_link_libraries(fuzz_cli_survey_study ${PROJECT_NAME}_batch ${PROJECT_NAME}_core ${catkin_LIBRARIES} Boost::program_options Threads::Threads
                        -fsanitize=fuzzer)
  # the message conversions alone (not the whole ROS layer)
  add_executable(fuzz_msg_validators test/fuzz/fuzz_msg_validators.cpp src/ros/conversions.cpp)
  target_compile_options(fuzz_msg_validators PRIVATE ${MROBOT_WARNINGS} -fsanitize=fuzzer)
  target_link_libraries(fuzz_msg_validators ${PROJECT_NAME}_core ${VEHICLE_SIMS_ROS} ${catkin_LIBRARIES} -fsanitize=fuzzer)
  add_dependencies(fuzz_msg_validators ${catkin_EXPORTED_TARGETS})
endif()
