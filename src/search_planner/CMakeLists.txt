cmake_minimum_required(VERSION 3.10)
project(search_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS geometry_msgs mrobot_msgs nav_msgs roscpp sensor_msgs std_msgs vehicle_sims visualization_msgs)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED nlopt)
find_package(yaml-cpp REQUIRED)
find_package(benchmark QUIET)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_camera
  CATKIN_DEPENDS geometry_msgs mrobot_msgs nav_msgs roscpp sensor_msgs std_msgs visualization_msgs
  DEPENDS Boost
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS} ${NLOPT_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})

set(SP_WARN -Wall -Wextra -Wpedantic -Werror)

# ROS-free core: information measure, payout tables, grids, planners, mission engine.
add_library(${PROJECT_NAME}_core
  src/energy.cpp
  src/energy_q_learning.cpp
  src/information.cpp
  src/payout.cpp
  src/planners.cpp
  src/q_learning.cpp
  src/roc.cpp
  src/roc_sensor.cpp
  src/search_grid.cpp
  src/search_mission.cpp
  src/study.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE ${SP_WARN})
# vehicle_sims_core (the one typed config-key reader, vehicle_sims/param_source.h) is ROS-free;
# by target in one CMake project (scripts/build.sh), else the library vehicle_sims exports.
if(TARGET vehicle_sims_core)
  set(SP_VEHICLE_SIMS_CORE vehicle_sims_core)
else()
  set(SP_VEHICLE_SIMS_CORE ${vehicle_sims_LIBRARIES})
endif()
target_link_libraries(${PROJECT_NAME}_core ${SP_VEHICLE_SIMS_CORE} ${NLOPT_LIBRARIES} ${YAML_CPP_LIBRARIES} yaml-cpp Threads::Threads)

# CLIs
add_executable(payout_table tools/payout_table.cpp)
target_compile_options(payout_table PRIVATE ${SP_WARN})
target_link_libraries(payout_table ${PROJECT_NAME}_core Boost::program_options)


add_executable(search_study tools/search_study.cpp)
target_compile_options(search_study PRIVATE ${SP_WARN})
target_link_libraries(search_study ${PROJECT_NAME}_core Threads::Threads Boost::program_options)


catkin_install_python(PROGRAMS scripts/plot_payout.py scripts/plot_study.py scripts/make_search_results.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Benchmarks (separate commands, never tests)
if(benchmark_FOUND)
  add_executable(bench_payout bench/bench_payout.cpp)
  target_compile_options(bench_payout PRIVATE ${SP_WARN})
  target_link_libraries(bench_payout ${PROJECT_NAME}_core benchmark::benchmark)
  add_executable(bench_replan bench/bench_replan.cpp)
  target_compile_options(bench_replan PRIVATE ${SP_WARN})
  target_link_libraries(bench_replan ${PROJECT_NAME}_core benchmark::benchmark)
  install(TARGETS bench_payout bench_replan RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# --- camera/apriltag sensor mode ---
# Sensor mode `camera`: simulated seabed camera with tag36h11 targets (its node is world_sims'
# camera_seabed_sim_node) + the AprilTag detector the vehicle runs. Core library
# ${PROJECT_NAME}_camera is ROS-free (OpenCV + apriltag).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(apriltag REQUIRED)
find_package(cv_bridge REQUIRED)
find_package(image_transport REQUIRED)

add_library(${PROJECT_NAME}_camera
  src/camera_apriltag_detector.cpp
  src/camera_look_trigger.cpp
  src/camera_seabed_renderer.cpp
  src/camera_sensor.cpp
)
include_directories(SYSTEM ${OpenCV_INCLUDE_DIRS})
target_compile_options(${PROJECT_NAME}_camera PRIVATE ${SP_WARN})
# image_u8_destroy lives in libapriltag-utils in Debian's apriltag 3.3.
# CameraSensor uses SearchGrid (search_grid.h) from ${PROJECT_NAME}_core.
target_link_libraries(${PROJECT_NAME}_camera ${PROJECT_NAME}_core ${OpenCV_LIBS} apriltag::apriltag apriltag::apriltag-utils)

add_executable(apriltag_detector_node nodes/apriltag_detector_node.cpp)
target_include_directories(apriltag_detector_node SYSTEM PRIVATE ${cv_bridge_INCLUDE_DIRS} ${image_transport_INCLUDE_DIRS})
target_compile_options(apriltag_detector_node PRIVATE ${SP_WARN})
target_link_libraries(apriltag_detector_node ${PROJECT_NAME}_camera ${PROJECT_NAME}_core ${catkin_LIBRARIES}
  ${cv_bridge_LIBRARIES} ${image_transport_LIBRARIES})
add_dependencies(apriltag_detector_node ${catkin_EXPORTED_TARGETS})

add_executable(camera_roc_study tools/camera_roc_study.cpp)
target_compile_options(camera_roc_study PRIVATE ${SP_WARN})
target_link_libraries(camera_roc_study ${PROJECT_NAME}_camera ${PROJECT_NAME}_core ${OpenCV_LIBS} Boost::program_options)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_camera
    test/test_camera_renderer.cpp
    test/test_apriltag_detector.cpp
    test/test_camera_look_trigger.cpp
    test/test_camera_sensor.cpp)
  if(TARGET test_camera)
    target_compile_options(test_camera PRIVATE ${SP_WARN})
    target_link_libraries(test_camera ${PROJECT_NAME}_camera ${GTEST_MAIN_LIBRARIES})
  endif()
  catkin_add_gtest(test_camera_roc_study_cli test/test_camera_roc_study_cli.cpp)
  target_compile_options(test_camera_roc_study_cli PRIVATE ${SP_WARN})
  #catkin_lint: ignore_once external_directory  (vehicle_sims' test/cli_run.h, the CLI runner of every package's tests; tests are never installed)
  target_include_directories(test_camera_roc_study_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test)
  target_compile_definitions(test_camera_roc_study_cli PRIVATE CAMERA_ROC_STUDY_EXE="$<TARGET_FILE:camera_roc_study>")
  target_link_libraries(test_camera_roc_study_cli ${GTEST_MAIN_LIBRARIES})
  add_dependencies(test_camera_roc_study_cli camera_roc_study)
  add_rostest_gtest(test_apriltag_trigger_io test/apriltag_detector_waypoints.test test/test_apriltag_trigger_io.cpp)
  if(TARGET test_apriltag_trigger_io)
    target_compile_options(test_apriltag_trigger_io PRIVATE ${SP_WARN})
    target_link_libraries(test_apriltag_trigger_io ${PROJECT_NAME}_camera ${catkin_LIBRARIES})
    add_dependencies(test_apriltag_trigger_io apriltag_detector_node ${catkin_EXPORTED_TARGETS})
  endif()
endif()

install(TARGETS apriltag_detector_node camera_roc_study ${PROJECT_NAME}_camera
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# --- end camera/apriltag sensor mode ---

install(TARGETS payout_table ${PROJECT_NAME}_core search_study
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# camera_search.yaml of the camera sensor mode: $(find search_planner)/config in both spaces
install(DIRECTORY config/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_information test/test_information.cpp)
  target_compile_options(test_information PRIVATE ${SP_WARN})
  target_link_libraries(test_information ${PROJECT_NAME}_core ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_payout_table test/test_payout_table.cpp)
  target_compile_options(test_payout_table PRIVATE ${SP_WARN})
  target_link_libraries(test_payout_table ${PROJECT_NAME}_core ${GTEST_MAIN_LIBRARIES})

  catkin_add_gtest(test_payout_cli test/test_payout_cli.cpp)
  target_compile_options(test_payout_cli PRIVATE ${SP_WARN})
  #catkin_lint: ignore_once external_directory  (vehicle_sims' test/cli_run.h, the CLI runner of every package's tests; tests are never installed)
  target_include_directories(test_payout_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test)
  target_compile_definitions(test_payout_cli PRIVATE PAYOUT_TABLE_EXE="$<TARGET_FILE:payout_table>")
  target_link_libraries(test_payout_cli ${GTEST_MAIN_LIBRARIES})
  add_dependencies(test_payout_cli payout_table)

  catkin_add_gtest(test_search_study_cli test/test_search_study_cli.cpp)
  target_compile_options(test_search_study_cli PRIVATE ${SP_WARN})
  #catkin_lint: ignore_once external_directory  (vehicle_sims' test/cli_run.h, the CLI runner of every package's tests; tests are never installed)
  target_include_directories(test_search_study_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test)
  target_compile_definitions(test_search_study_cli PRIVATE SEARCH_STUDY_EXE="$<TARGET_FILE:search_study>")
  target_link_libraries(test_search_study_cli ${GTEST_MAIN_LIBRARIES})
  add_dependencies(test_search_study_cli search_study)

  catkin_add_gtest(test_search_mission test/test_search_mission.cpp)
  target_compile_options(test_search_mission PRIVATE ${SP_WARN})
  get_filename_component(SP_REAL_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  target_compile_definitions(test_search_mission PRIVATE SEARCH_CONFIG_DIR="${SP_REAL_DIR}/../../config/search")
  target_link_libraries(test_search_mission ${PROJECT_NAME}_core ${GTEST_MAIN_LIBRARIES})
endif()

# libFuzzer harnesses (scripts/fuzz.sh): only in the clang sanitizer build space (-DMROBOT_FUZZ=ON).
if(MROBOT_FUZZ)
  # the harnesses set ROS_PACKAGE_PATH to the workspace's src folder (test/fuzz/fuzz_cli_common.h)
  get_filename_component(MROBOT_FUZZ_PACKAGE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/.." REALPATH)
  #catkin_lint: skip  (harnesses of the sanitizer build space only: never installed)
  foreach(h fuzz_search_map fuzz_mission_config fuzz_cli_values)
    add_executable(${h} test/fuzz/${h}.cpp)
    target_include_directories(${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test/fuzz)
    target_compile_options(${h} PRIVATE ${SP_WARN} -fsanitize=fuzzer)
    target_link_libraries(${h} ${PROJECT_NAME}_core -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(fuzz_cli_values Boost::program_options)  # vehicle_sims/cli.h
  # the CLIs' real main()s, renamed (test/fuzz/cli/*.cpp), called in-process with --check-args
  add_executable(fuzz_cli_search_tools test/fuzz/fuzz_cli_search_tools.cpp test/fuzz/cli/search_study.cpp
                 test/fuzz/cli/payout_table.cpp test/fuzz/cli/camera_roc_study.cpp)
  target_include_directories(fuzz_cli_search_tools PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test/fuzz tools)
  target_compile_options(fuzz_cli_search_tools PRIVATE ${SP_WARN} -fsanitize=fuzzer)
  target_compile_definitions(fuzz_cli_search_tools PRIVATE MROBOT_FUZZ_PACKAGE_PATH="${MROBOT_FUZZ_PACKAGE_PATH}" SEARCH_PLANNER_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
  target_link_libraries(fuzz_cli_search_tools search_planner_camera search_planner_core ${OpenCV_LIBS} Threads::Threads
                        Boost::program_options -fsanitize=fuzzer)
endif()
