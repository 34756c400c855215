#!/usr/bin/env bash
# Installs what is missing (setup.sh) and builds the catkin workspace in Release mode.
# Usage: scripts/build.sh [extra catkin_make args]   (MROBOT_JOBS=N to set parallelism)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
bash "$MROBOT_WS/scripts/setup.sh"
cd "$MROBOT_WS"
mkdir -p build
JOBS="${MROBOT_JOBS:-$(nproc)}"
echo "build: catkin_make -j$JOBS (log: build/last_build.log)"
set +e
catkin_make -j"$JOBS" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
  -DCATKIN_ENABLE_TESTING=ON "$@" > build/last_build.log 2>&1
rc=$?
set -e
grep -E "warning:|error:" build/last_build.log | head -40 || true
if [ $rc -ne 0 ]; then
  tail -40 build/last_build.log
  echo "build: FAILED (exit $rc), see build/last_build.log" >&2
  exit $rc
fi
echo "build: ok"
