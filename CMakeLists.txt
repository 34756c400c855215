# mrobot workspace entry point (this is NOT a catkin package; the packages are in src/).
#
#   cmake -S . -B build/toplevel && cmake --build build/toplevel   # builds the catkin workspace
#   ctest --test-dir build/toplevel --output-on-failure            # runs the mission tests
#
# The `workspace` target runs scripts/build.sh (setup of Debian packages + catkin_make).
# Every launch file test/*.test is an end-to-end mission rostest (simulators + mrobot under
# sim time) and is registered here with CTest; each writes a JUnit XML file into
# build/test_results/missions/ which scripts/test_summary.py counts with the package tests.
cmake_minimum_required(VERSION 3.10)
project(mrobot_workspace NONE)
enable_testing()

add_custom_target(workspace ALL
  COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/build.sh
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "catkin_make of the mrobot workspace"
  USES_TERMINAL)

file(GLOB MISSION_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/test/*.test)
foreach(test_file ${MISSION_TESTS})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME mission.${test_name}
    COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/run_rostest.sh ${test_file}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(mission.${test_name} PROPERTIES TIMEOUT 900)
endforeach()
