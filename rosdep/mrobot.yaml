# rosdep keys of the system dependencies that the package.xml files of src/ name, resolved
# to Debian bookworm's packages. scripts/lint.sh builds a rosdep database from this file
# alone (no download) so that catkin_lint can check that every dependency is a known key;
# it also checks that each Debian package here is declared in the workspace manifest
# (package.xml, <debian_depend>), which scripts/setup.sh installs.
apriltag:
  debian: [libapriltag-dev]
benchmark:
  debian: [libbenchmark-dev]
boost:
  debian: [libboost-all-dev]
eigen:
  debian: [libeigen3-dev]
gtest:
  debian: [libgtest-dev]
libopencv-dev:
  debian: [libopencv-dev]
nlopt:
  debian: [libnlopt-cxx-dev]
pcg-cpp:
  debian: [libpcg-cpp-dev]
python3-matplotlib:
  debian: [python3-matplotlib]
python3-yaml:
  debian: [python3-yaml]
yaml-cpp:
  debian: [libyaml-cpp-dev]
