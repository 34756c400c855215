#!/usr/bin/env bash
# Renders what rviz shows to PNG files, headless (Xvfb), for a live mission or a bag replay.
# A ROS master must be running (ROS_MASTER_URI) with the mission or `rosbag play --clock`.
#
# Usage: scripts/rviz_snapshot.sh CONFIG.rviz OUT_PREFIX [WAIT_S] [COUNT] [INTERVAL_S]
#   waits WAIT_S wall seconds after rviz started (default 15), then writes COUNT (default 1)
#   screenshots OUT_PREFIX.png or OUT_PREFIX-<k>.png, INTERVAL_S apart (default 5).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
[ $# -ge 2 ] || { sed -n '2,8p' "$0"; exit 2; }
config="$(readlink -f "$1")"; prefix="$2"; wait_s="${3:-15}"; count="${4:-1}"; interval="${5:-5}"
[ -f "$config" ] || { echo "rviz_snapshot: no such rviz config: $config" >&2; exit 2; }
mkdir -p "$(dirname "$prefix")"
command -v Xvfb >/dev/null && command -v import >/dev/null || bash "$MROBOT_WS/scripts/setup.sh"

disp=90
while [ -e "/tmp/.X11-unix/X$disp" ] || [ -e "/tmp/.X$disp-lock" ]; do disp=$((disp + 1)); done
Xvfb ":$disp" -screen 0 1600x1000x24 -nolisten tcp > /dev/null 2>&1 &
xvfb_pid=$!
cleanup() { kill "${rviz_pid:-}" 2>/dev/null || true; sleep 1; kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT
export DISPLAY=":$disp"
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$disp" ] && break; sleep 0.1; done
mrobot_source_devel
rviz -d "$config" > "${prefix}.rviz.log" 2>&1 &
rviz_pid=$!
sleep "$wait_s"
for k in $(seq "$count"); do
  out="${prefix}.png"; [ "$count" -gt 1 ] && out="${prefix}-${k}.png"
  kill -0 "$rviz_pid" 2>/dev/null || { echo "rviz_snapshot: rviz died, see ${prefix}.rviz.log" >&2; exit 1; }
  import -window root "$out"
  echo "rviz_snapshot: wrote $out"
  [ "$k" -lt "$count" ] && sleep "$interval"
done
