#!/usr/bin/env bash
# THE test command (README): installs what is missing, builds the workspace, runs every
# gtest and rostest of the packages and the end-to-end mission rostests of test/, and prints
# the totals as `N passed, M failed`. Exit status is non-zero if any test failed or errored,
# or if a registered test left no result file.
#   scripts/test.sh --sanitize   runs the sanitizer tier instead (scripts/sanitize.sh)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$MROBOT_WS"
if [ "${1:-}" = "--sanitize" ]; then
  shift
  exec bash scripts/sanitize.sh "$@"
fi
[ $# -eq 0 ] || { echo "test: unknown argument '$1' (expected --sanitize or nothing)" >&2; exit 2; }
JOBS="${MROBOT_JOBS:-$(nproc)}"

bash scripts/setup.sh                    # a bare machine has no cmake yet: install first
cmake -S . -B build/toplevel > /dev/null
cmake --build build/toplevel            # scripts/build.sh: setup + catkin_make
mrobot_source_devel

results=build/test_results
rm -rf "$results"
mkdir -p "$results"
echo "test: building test executables"
make -C build tests -j"$JOBS" > build/last_tests_build.log 2>&1 \
  || { tail -40 build/last_tests_build.log; echo "test: building the tests FAILED"; exit 1; }

# Every result file the run must leave: one per test the packages registered with catkin
# (CTest names them _ctest_<pkg>_<gtest|rostest|nosetests>_<name>) and one per mission test.
ctest --test-dir build -N \
  | sed -n 's/^ *Test *#[0-9]*: _ctest_\([a-z_]*\)_\(gtest\|rostest\|nosetests\)_\(.*\)$/\1 \2 \3/p' \
  | while read -r pkg type name; do
      case "$type" in
        rostest) echo "$pkg/rostest-${name%.test}.xml" ;;
        *) echo "$pkg/$type-$name.xml" ;;
      esac
    done > "$results/expected.txt"
for t in test/*.test; do echo "missions/rostest-$(basename "$t" .test).xml"; done >> "$results/expected.txt"
[ -s "$results/expected.txt" ] || { echo "test: no test is registered (ctest -N of build/ lists none)"; exit 1; }

echo "test: dependency check (every build input, library, import and command declared)"
python3 scripts/check_deps.py --junit "$results/dependencies/check_deps.xml" || true
python3 test/scripts/test_check_deps.py "$results/dependencies/test_check_deps.xml" \
  > build/last_test_check_deps.log 2>&1 || echo "test: test_check_deps FAILED, see build/last_test_check_deps.log"
printf '%s\n' dependencies/check_deps.xml dependencies/test_check_deps.xml >> "$results/expected.txt"
# the script tests of test/scripts/: name and what it shows
script_tests=(
  "launch_guard|launch guard (kill -9 of a launcher leaves no process of its launch)"
  "master_restart|master restart (nodes register again with a new master)"
  "rviz_view|rviz views (the tracking view looks at the basin; snapshot check)"
  "docs|docs match the code (layout table, one fidelity page per package, no process words)"
)
for entry in "${script_tests[@]}"; do
  name="${entry%%|*}"
  echo "test: ${entry#*|}"
  python3 "test/scripts/test_$name.py" "$results/scripts/test_$name.xml" \
    > "build/last_test_$name.log" 2>&1 || echo "test: test_$name FAILED, see build/last_test_$name.log"
  echo "scripts/test_$name.xml" >> "$results/expected.txt"
done

echo "test: C++ formatting (clang-format, .clang-format; scripts/check_format.sh)"
bash scripts/check_format.sh > build/last_check_format.log 2>&1 \
  || echo "test: check_format FAILED, see build/last_check_format.log (fix: scripts/check_format.sh --fix)"
echo "format/clang_format.xml" >> "$results/expected.txt"
echo "test: clang-tidy, the house checks of .clang-tidy (scripts/check_tidy.sh)"
bash scripts/check_tidy.sh > build/last_check_tidy_summary.log 2>&1 \
  || echo "test: check_tidy FAILED, see build/last_check_tidy_summary.log"
echo "tidy/clang_tidy.xml" >> "$results/expected.txt"
echo "test: catkin_lint -W2 with the rosdep check of system dependencies (scripts/lint.sh)"
bash scripts/lint.sh --junit "$results/lint/catkin_lint.xml" > build/last_lint.log 2>&1 \
  || echo "test: catkin_lint FAILED, see build/last_lint.log"
echo "lint/catkin_lint.xml" >> "$results/expected.txt"

echo "test: package gtests and rostests ($(grep -vc '^missions/' "$results/expected.txt") result files expected)"
set +e
make -C build run_tests -j1 > build/last_run_tests.log 2>&1
echo "make_run_tests $?" >> "$results/status.txt"
echo "test: mission rostests (test/*.test)"
ctest --test-dir build/toplevel --output-on-failure ${MROBOT_CTEST_ARGS:-} > build/last_missions.log 2>&1
ctest_rc=$?
grep -E "tests passed|Test +#" build/last_missions.log || true
echo "test: install space (the build installed into a temporary prefix, a mission run from it)"
echo "install/install_space.xml" >> "$results/expected.txt"
python3 scripts/test_install.py --junit "$results/install/install_space.xml" > build/last_install_test.log 2>&1 \
  || echo "test: the install-space test FAILED, see build/last_install_test.log"
echo "test: the catkin-tools build (every package in its own CMake project, as the README's catkin build)"
echo "catkin_tools/catkin_tools.xml" >> "$results/expected.txt"
python3 test/scripts/test_catkin_tools.py "$results/catkin_tools/catkin_tools.xml" > build/last_catkin_tools_test.log 2>&1 \
  || echo "test: the catkin-tools build test FAILED, see build/last_catkin_tools_test.log and build/last_catkin_tools_build.log"
set -e
# a failed mission test shows as its failed cases (or its missing result file) in the summary
[ $ctest_rc -eq 0 ] || echo "test: a mission rostest failed, see build/last_missions.log"
echo "== test results =="
python3 scripts/test_summary.py "$results"
