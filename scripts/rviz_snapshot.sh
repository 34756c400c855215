#!/usr/bin/env bash
# Renders what rviz shows to PNG files, headless (Xvfb), for a live mission or a bag replay.
# A ROS master must be running (ROS_MASTER_URI) with the mission or `rosbag play --clock`
# (without one within MROBOT_RVIZ_MASTER_WAIT_S, default 20 s, it stops with exit 2).
#
# Usage: scripts/rviz_snapshot.sh CONFIG.rviz OUT_PREFIX [WAIT_S] [COUNT] [INTERVAL_S]
#   waits WAIT_S wall seconds after rviz started (default 15), then writes COUNT (default 1)
#   screenshots OUT_PREFIX.png or OUT_PREFIX-<k>.png, INTERVAL_S apart (default 5).
# The first screenshot waits (up to MROBOT_RVIZ_READY_S more seconds, default 40) until rviz
# shows its 3D view (check_snapshot.py --view-only), not its splash screen. An rviz still on
# its splash then is restarted once: rviz 1.14 can deadlock while it loads its plugins if tf2
# logs a warning at that moment (tf2's console_bridge lock against the dynamic loader's).
# For a replay: with MROBOT_RVIZ_READY_FILE set, the file is created once the 3D view is up (so
# that the bag is played into a ready rviz); with MROBOT_RVIZ_GO_FILE set, the screenshots wait
# until that file exists (the player has finished), then 2 s for rviz to draw the last data.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
[ $# -ge 2 ] || { sed -n '2,8p' "$0"; exit 2; }
config="$(readlink -f "$1")"; prefix="$2"; wait_s="${3:-15}"; count="${4:-1}"; interval="${5:-5}"
[ -f "$config" ] || { echo "rviz_snapshot: no such rviz config: $config" >&2; exit 2; }
# rviz would only show "Could not contact ROS master" (and this script wait minutes for its
# view): a master that is starting gets MROBOT_RVIZ_MASTER_WAIT_S (default 20) wall seconds
t_master=$SECONDS
until rosnode list > /dev/null 2>&1; do
  if [ $((SECONDS - t_master)) -ge "${MROBOT_RVIZ_MASTER_WAIT_S:-20}" ]; then
    echo "rviz_snapshot: no ROS master at ${ROS_MASTER_URI:-http://localhost:11311}: start the mission (or rosbag play --clock) first" >&2
    exit 2
  fi
  sleep 0.5
done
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
ready_s="${MROBOT_RVIZ_READY_S:-40}"
start_rviz() {
  rviz -d "$config" >> "${prefix}.rviz.log" 2>&1 &
  rviz_pid=$!
}
# shows rviz its 3D view? (a screenshot checked against the config's background colour)
view_up() {
  import -window root "${prefix}.probe.png" 2> /dev/null \
    && python3 "$MROBOT_WS/scripts/check_snapshot.py" "${prefix}.probe.png" --rviz "$config" --view-only > /dev/null 2>&1
}
# waits up to $1 s for the 3D view; 0 when it is up
wait_view() {
  local t0=$SECONDS
  while ! view_up; do
    kill -0 "$rviz_pid" 2>/dev/null || return 1
    [ $((SECONDS - t0)) -ge "$1" ] && return 1
    sleep 2
  done
}
: > "${prefix}.rviz.log"
start_rviz
sleep "$wait_s"
if ! wait_view "$ready_s"; then
  echo "rviz_snapshot: rviz did not show its 3D view ${ready_s} s after the wait: restarting it once" | tee -a "${prefix}.rviz.log" >&2
  kill "$rviz_pid" 2>/dev/null || true
  sleep 1
  kill -9 "$rviz_pid" 2>/dev/null || true
  start_rviz
  sleep "$wait_s"
  wait_view "$ready_s" || echo "rviz_snapshot: rviz still shows no 3D view; taking the snapshot anyway" >&2
fi
rm -f "${prefix}.probe.png"
if [ -n "${MROBOT_RVIZ_READY_FILE:-}" ]; then touch "$MROBOT_RVIZ_READY_FILE"; fi
if [ -n "${MROBOT_RVIZ_GO_FILE:-}" ]; then
  t0=$SECONDS
  while [ ! -e "$MROBOT_RVIZ_GO_FILE" ]; do
    [ $((SECONDS - t0)) -ge "${MROBOT_RVIZ_GO_TIMEOUT_S:-900}" ] && { echo "rviz_snapshot: no $MROBOT_RVIZ_GO_FILE after ${MROBOT_RVIZ_GO_TIMEOUT_S:-900} s" >&2; exit 1; }
    sleep 0.5
  done
  sleep 2
fi
for k in $(seq "$count"); do
  out="${prefix}.png"; [ "$count" -gt 1 ] && out="${prefix}-${k}.png"
  kill -0 "$rviz_pid" 2>/dev/null || { echo "rviz_snapshot: rviz died, see ${prefix}.rviz.log" >&2; exit 1; }
  import -window root "$out"
  echo "rviz_snapshot: wrote $out"
  if [ "$k" -lt "$count" ]; then sleep "$interval"; fi
done
exit 0
