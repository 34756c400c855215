cmake_minimum_required(VERSION 3.10)
project(tracking_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ROS-free but for roslib (defaultConfigDir, in tracking_planner_paths): no node, no message.
find_package(catkin REQUIRED COMPONENTS roslib search_planner vehicle_sims)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(benchmark QUIET)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_paths
  CATKIN_DEPENDS roslib search_planner vehicle_sims
  DEPENDS EIGEN3
)

set(TP_WARN -Wall -Wextra -Wpedantic -Werror)
include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The shipped trials (the workspace's config/tracking) belong to this package: config/ is a
# symlink to ../../config/tracking (devel space, $(find tracking_planner)/config) and is
# installed as share/tracking_planner/config; defaultConfigDir() finds it at run time.
get_filename_component(TP_CONFIG_REAL "${CMAKE_CURRENT_SOURCE_DIR}/config" REALPATH)  # the symlink's target
#catkin_lint: ignore_once external_directory  (the symlink's target, the workspace's config/tracking)
install(DIRECTORY ${TP_CONFIG_REAL}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)

# ---------------------------------------------------------------------------
# ROS-free core library (no roscpp). The collaborative planner appends its
# sources to TP_CORE_SOURCES in the marked section below.
set(TP_CORE_SOURCES
  src/trilateration.cpp
  src/particle_filter.cpp
  src/trial_world.cpp
  src/target_tracker.cpp
  src/pcrlb.cpp
  src/trial_config.cpp
  src/planners.cpp
  src/tracking_lead.cpp
  src/tracking_vehicles.cpp
  src/tracking_mission.cpp
  src/world_acoustics.cpp
)

# --- planner ---
# Look-ahead payout maps, goal selection, Algorithm 3 Q-learning, the collaborative Q-learning planner
# (docs/fidelity/tracking_planner.md, "Collaborative 3-UUV planner"). This section runs before add_library, so the
# sources are appended to the core list; the test/bench targets may name
# ${PROJECT_NAME}_core before it is defined (CMake resolves link targets at generate time).
list(APPEND TP_CORE_SOURCES
  src/lookahead.cpp
  src/goal_selection.cpp
  src/multi_qlearning.cpp
  src/collaborative_qlearning_planner.cpp
)
if(CATKIN_ENABLE_TESTING)
  foreach(t test_lookahead test_goal_selection test_multi_qlearning test_collaborative_qlearning_steps
           test_collaborative_qlearning_planner)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_compile_options(${t} PRIVATE ${TP_WARN})
    target_link_libraries(${t} ${PROJECT_NAME}_core ${PROJECT_NAME}_paths gtest_main)
  endforeach()
  # test_collaborative_qlearning_steps also checks the planner with the real sonar equation and Eq. 4.24 payout.
  target_compile_definitions(test_collaborative_qlearning_steps PRIVATE TRACKING_PLANNER_TEST_REAL_MODELS)
endif()
if(benchmark_FOUND)
  add_executable(${PROJECT_NAME}_bench bench/tracking_planner_bench.cpp)
  target_compile_options(${PROJECT_NAME}_bench PRIVATE ${TP_WARN})
  target_link_libraries(${PROJECT_NAME}_bench ${PROJECT_NAME}_core benchmark::benchmark)
  install(TARGETS ${PROJECT_NAME}_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
# --- end planner ---

list(SORT TP_CORE_SOURCES)
add_library(${PROJECT_NAME}_core ${TP_CORE_SOURCES})
target_compile_options(${PROJECT_NAME}_core PRIVATE ${TP_WARN})
# search_planner_core (ROC / information measure) is ROS-free; only its library is linked.
# vehicle_sims_core (the vehicle models of the batch world) is ROS-free; only it is linked.
# By target in one CMake project (scripts/build.sh), else (catkin build: a CMake project per
# package) the library vehicle_sims exports.
if(TARGET vehicle_sims_core)
  set(TP_VEHICLE_SIMS_CORE vehicle_sims_core)
else()
  set(TP_VEHICLE_SIMS_CORE ${vehicle_sims_LIBRARIES})
endif()
target_link_libraries(${PROJECT_NAME}_core ${search_planner_LIBRARIES} ${TP_VEHICLE_SIMS_CORE} yaml-cpp)
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})
# defaultConfigDir(): $(find tracking_planner)/config through roslib (no roscpp), kept out
# of the ROS-free core
add_library(${PROJECT_NAME}_paths src/config_paths.cpp)
target_compile_options(${PROJECT_NAME}_paths PRIVATE ${TP_WARN})
target_link_libraries(${PROJECT_NAME}_paths ${roslib_LIBRARIES})

# Batch runner (no ROS master): rosrun tracking_planner tracking_trials --help
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
add_executable(tracking_trials tools/tracking_trials.cpp)
target_compile_options(tracking_trials PRIVATE ${TP_WARN})
target_link_libraries(tracking_trials ${PROJECT_NAME}_core ${PROJECT_NAME}_paths Boost::program_options Threads::Threads)

# Benchmarks (separate commands printing figures, never tests)
if(benchmark_FOUND)
  add_executable(bench_tracking bench/bench_tracking.cpp)
  target_compile_options(bench_tracking PRIVATE ${TP_WARN})
  target_link_libraries(bench_tracking ${PROJECT_NAME}_core ${PROJECT_NAME}_paths benchmark::benchmark)
  install(TARGETS bench_tracking RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

catkin_install_python(PROGRAMS scripts/plot_tracking.py scripts/make_tracking_results.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_paths tracking_trials
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(t test_world_acoustics test_trilateration test_particle_filter test_particle_filter_cv test_mission test_fault_trial test_tracking_lead test_target_tracker)
    catkin_add_gtest(${t} test/${t}.cpp)
    target_compile_options(${t} PRIVATE ${TP_WARN})
    target_link_libraries(${t} ${PROJECT_NAME}_core ${PROJECT_NAME}_paths gtest_main)
  endforeach()
  catkin_add_gtest(test_tracking_trials_cli test/test_tracking_trials_cli.cpp)
  target_compile_options(test_tracking_trials_cli PRIVATE ${TP_WARN})
  #catkin_lint: ignore_once external_directory  (vehicle_sims' test/cli_run.h, the CLI runner of every package's tests; tests are never installed)
  target_include_directories(test_tracking_trials_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test)
  target_compile_definitions(test_tracking_trials_cli PRIVATE TRACKING_TRIALS_BIN="$<TARGET_FILE:tracking_trials>")
  target_link_libraries(test_tracking_trials_cli ${PROJECT_NAME}_core ${PROJECT_NAME}_paths gtest_main)
  add_dependencies(test_tracking_trials_cli tracking_trials)
endif()

# libFuzzer harnesses (scripts/fuzz.sh): only in the clang sanitizer build space (-DMROBOT_FUZZ=ON).
if(MROBOT_FUZZ)
  # the harnesses set ROS_PACKAGE_PATH to the workspace's src folder (test/fuzz/fuzz_cli_common.h)
  get_filename_component(MROBOT_FUZZ_PACKAGE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/.." REALPATH)
  #catkin_lint: skip  (harnesses of the sanitizer build space only: never installed)
  foreach(h fuzz_trial_files fuzz_range_reports)
    add_executable(${h} test/fuzz/${h}.cpp)
    target_include_directories(${h} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test/fuzz)
    target_compile_options(${h} PRIVATE ${TP_WARN} -fsanitize=fuzzer)
    target_link_libraries(${h} ${PROJECT_NAME}_core -fsanitize=fuzzer)
  endforeach()
  # the CLI's real main(), renamed (test/fuzz/cli/tracking_trials.cpp), called in-process with --check-args
  add_executable(fuzz_cli_tracking_trials test/fuzz/fuzz_cli_tracking_trials.cpp test/fuzz/cli/tracking_trials.cpp)
  target_compile_definitions(fuzz_cli_tracking_trials PRIVATE MROBOT_FUZZ_PACKAGE_PATH="${MROBOT_FUZZ_PACKAGE_PATH}"
    MROBOT_FUZZ_TRIALS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/../../test/config/tracking_trial1_short.yaml")
  target_include_directories(fuzz_cli_tracking_trials PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../vehicle_sims/test/fuzz)
  target_compile_options(fuzz_cli_tracking_trials PRIVATE ${TP_WARN} -fsanitize=fuzzer)
  target_link_libraries(fuzz_cli_tracking_trials ${PROJECT_NAME}_core ${PROJECT_NAME}_paths Boost::program_options Threads::Threads -fsanitize=fuzzer)
endif()
