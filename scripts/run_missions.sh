#!/usr/bin/env bash
# THE main job (README): builds what is missing, then runs each thesis mission headless at
# accelerated sim time, recording a bag, taking rviz snapshots of the live run and of a bag
# replay, recomputing and checking the metrics from the bag, and running the batch studies that
# reproduce the thesis's tables and figures. Everything goes into results/ (or $1), with a
# summary.md that opens with one row per mission and study (failures first).
#
# Exit status: 0 only when every mission reached COMPLETE, every bag check passed, its end and
# replay snapshots show its truth path (scripts/check_snapshot.py) and every
# study succeeded; 1 otherwise.
#
# Usage: scripts/run_missions.sh [OUT_DIR]
#   env: MROBOT_RATE          requested sim speed-up of the survey and search missions (default
#                             300: all three missions run a lockstep clock, so their results do
#                             not depend on the rate and the rate is only a ceiling)
#        MROBOT_TRACKING_RATE the same for the tracking mission (default 300)
#        MROBOT_FULL=1        the batch studies at the seeds of the published tables (100 for
#                             search, 10 for tracking, 30 for the survey); the default runs
#                             10 / 2 / 5 seeds, enough to check that every study works
#        MROBOT_SEEDS=N       the search study's seeds (overrides the above)
#        MROBOT_ONLY="a b"    run only these rows (survey search tracking payout search_study
#                             survey_study tracking_trials)
#        MROBOT_SURVEY_ARGS, MROBOT_SEARCH_ARGS, MROBOT_TRACKING_ARGS
#                             extra roslaunch arguments for one mission, e.g.
#                             MROBOT_SURVEY_ARGS="overlay:=$PWD/test/config/survey_bad_swath.yaml"
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$MROBOT_WS"
OUT="$(mkdir -p "${1:-results}" && cd "${1:-results}" && pwd)"
RATE="${MROBOT_RATE:-300}"
FULL="${MROBOT_FULL:-0}"
TRATE="${MROBOT_TRACKING_RATE:-300}"
ONLY="${MROBOT_ONLY:-}"
bash scripts/build.sh || exit 1
mrobot_source_devel
export ROS_MASTER_URI="http://127.0.0.1:${MROBOT_MASTER_PORT:-11511}"
ROWS="$OUT/.rows.tsv"       # name \t status \t duration \t headline \t detail-markdown-file
: > "$ROWS"
DETAILS="$OUT/.details"
rm -rf "$DETAILS"; mkdir -p "$DETAILS"

wanted() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }

stop_launch() {  # SIGINT lets rosbag close its bag cleanly
  local pid=$1
  kill -INT "$pid" 2>/dev/null || true
  for _ in $(seq 60); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.5; done
  kill -TERM "$pid" 2>/dev/null || true; sleep 2; kill -KILL "$pid" 2>/dev/null || true
}

json_field() {  # json_field FILE KEY DEFAULT
  python3 - "$1" "$2" "$3" <<'PY'
import json, sys
try:
    v = json.load(open(sys.argv[1])).get(sys.argv[2], sys.argv[3])
except Exception:
    v = sys.argv[3]
print("%.1f" % v if isinstance(v, float) else v)
PY
}

start_core() {
  "${MROBOT_GUARD[@]}" roslaunch --core -p "${ROS_MASTER_URI##*:}" > /dev/null 2>&1 &
  echo $!
}

run_mission() {  # run_mission NAME TIMEOUT_S HEADLINE_KEY [launch args...]
  local name=$1 timeout=$2 key=$3; shift 3
  wanted "$name" || return 0
  local dir="$OUT/$name" t0=$SECONDS
  mkdir -p "$dir"; rm -f "$dir/$name".bag* "$dir/status.json"
  echo "== mission $name (rate ${RATE}x) =="
  local cpid; cpid=$(start_core)
  "${MROBOT_GUARD[@]}" roslaunch --wait "launch/$name.launch" record:=true bag:="$dir/$name.bag" rate:="$RATE" "$@" \
    > "$dir/roslaunch.log" 2>&1 &
  local lpid=$!
  bash scripts/rviz_snapshot.sh "rviz/$name.rviz" "$dir/live" 20 1 > "$dir/snapshot_live.log" 2>&1 &
  local spid=$!
  # progress lines (with an ETA) on the console every 15 s, the status log in wait.log
  : > "$dir/wait.log"
  python3 scripts/wait_mission.py --timeout "$timeout" --json "$dir/status.json" --progress-every 15 \
    2> >(tee -a "$dir/wait.log" | sed -u "s/^wait_mission: /  [$name] /" >&2) >> "$dir/wait.log"
  local rc=$?
  tail -2 "$dir/wait.log"
  # the mission is over: close the bag now (rosnode kill = a clean shutdown of rosbag), so that
  # it ends with the final status instead of running on through the snapshots
  local recorder=/recorder; [ "$name" = survey ] && recorder=/survey_bag
  sleep 1; rosnode kill "$recorder" > /dev/null 2>&1 || true
  wait "$spid" 2>/dev/null
  [ $rc -eq 0 ] && bash scripts/rviz_snapshot.sh "rviz/$name.rviz" "$dir/end" 8 1 > "$dir/snapshot_end.log" 2>&1
  stop_launch "$lpid"; stop_launch "$cpid"
  local state; state=$(json_field "$dir/status.json" state "no status")
  [ $rc -eq 2 ] && state="TIMEOUT ($state)"
  # a bag left .active (killed recorder) is reindexed and reported, never called clean
  local bagnote=""
  if [ -f "$dir/$name.bag.active" ]; then
    rosbag reindex "$dir/$name.bag.active" > "$dir/reindex.log" 2>&1 && mv "$dir/$name.bag.active" "$dir/$name.bag"
    bagnote=" (recorder did not close the bag: reindexed)"
  fi
  local bagcheck="no bag"
  if [ -f "$dir/$name.bag" ]; then
    if python3 scripts/bag_report.py "$dir/$name.bag" --out "$dir" --check > "$dir/bag_report.txt" 2>&1; then
      bagcheck="ok"
    else
      bagcheck="FAILED"
    fi
  fi
  if [ -f "$dir/$name.bag" ] && [ $rc -eq 0 ]; then
    # replay the bag into rviz and snapshot it, as a user inspecting a recorded mission would
    # play the whole bag in about 15 s of wall time, so that the snapshot shows the mission
    # from start to end (rviz keeps the last state when the player stops)
    local dur; dur=$(rosbag info --yaml --key=duration "$dir/$name.bag" 2>/dev/null || echo 300)
    local prate; prate=$(awk -v d="$dur" 'BEGIN { r = d / 15.0; if (r < 1) r = 1; printf "%.1f", r }')
    # rviz first, as a user would open it: the bag is played once its 3D view is up, and the
    # snapshot is taken when the player has finished
    cpid=$(start_core)
    local ready="$dir/replay.ready" go="$dir/replay.go"
    rm -f "$ready" "$go"
    MROBOT_RVIZ_READY_FILE="$ready" MROBOT_RVIZ_GO_FILE="$go" \
      bash scripts/rviz_snapshot.sh "rviz/$name.rviz" "$dir/replay" 3 1 > "$dir/snapshot_replay.log" 2>&1 &
    spid=$!
    local t_ready=$SECONDS
    while [ ! -e "$ready" ] && kill -0 "$spid" 2>/dev/null && [ $((SECONDS - t_ready)) -lt 150 ]; do sleep 0.5; done
    "${MROBOT_GUARD[@]}" roslaunch --wait launch/replay.launch bag:="$dir/$name.bag" mission:="$name" rviz:=false rate:="$prate" \
      > "$dir/replay.log" 2>&1 &
    local rpid=$!
    # the launch ends with the player (the bag played to its end); bounded in case it hangs
    local t_play=$SECONDS
    while kill -0 "$rpid" 2>/dev/null && [ $((SECONDS - t_play)) -lt 120 ]; do sleep 0.5; done
    touch "$go"
    wait "$spid" 2>/dev/null
    rm -f "$ready" "$go"
    stop_launch "$rpid"; stop_launch "$cpid"
  fi
  # the end and replay snapshots must show the mission: pixels of its truth path's colour
  local snapcheck="" display="UUV path (truth)"
  case "$name" in survey) display="USV path (truth)" ;; tracking) display="Target path (truth)" ;; esac
  : > "$dir/snapshot_check.txt"
  for img in end replay; do
    [ -f "$dir/$img.png" ] || continue
    python3 scripts/check_snapshot.py "$dir/$img.png" --rviz "rviz/$name.rviz" --display "$display" \
      >> "$dir/snapshot_check.txt" 2>&1 || snapcheck="$snapcheck $img"
  done
  local size="-"; [ -f "$dir/$name.bag" ] && size="$(du -m "$dir/$name.bag" | cut -f1) MB"
  local rate_ach; rate_ach=$(json_field "$dir/status.json" achieved_rate 0)
  local head; head="$key $(json_field "$dir/status.json" "$key" '?'); bag $size$bagnote; bag check $bagcheck; achieved ${rate_ach}x"
  local status="COMPLETE"
  { [ $rc -ne 0 ] || [ "$bagcheck" != ok ]; } && status="$state"
  [ $rc -eq 0 ] && [ "$bagcheck" != ok ] && status="BAG CHECK FAILED"
  [ "$status" = COMPLETE ] && [ -n "$snapcheck" ] && status="SNAPSHOT EMPTY:$snapcheck"
  printf '%s\t%s\t%s\t%s\t%s\n' "mission $name" "$status" "$((SECONDS - t0)) s" "$head" "$name" >> "$ROWS"
  {
    echo "## Mission: $name"
    echo
    echo "final state **$state** (wait_mission exit $rc); bag \`$name/$name.bag\` ($size); log \`$name/roslaunch.log\`"
    echo
    [ -f "$dir/${name}_report.md" ] && sed '1d' "$dir/${name}_report.md" | sed "s#](\(${name}_[a-z_]*\.png\))#]($name/\1)#g"
    grep "CHECK FAILED" "$dir/bag_report.txt" 2>/dev/null | sed 's/^/- /'
    grep "NOT SEEN\|no 3D view" "$dir/snapshot_check.txt" 2>/dev/null | sed 's/^/- /'
    for img in live end replay; do
      [ -f "$dir/$img.png" ] && echo "![$name rviz $img]($name/$img.png)"
    done
    echo
  } > "$DETAILS/$name.md"
}

run_study() {  # run_study NAME TITLE command...
  local name=$1 title=$2; shift 2
  wanted "$name" || return 0
  local t0=$SECONDS
  echo "== study $name =="
  mkdir -p "$OUT/$name"
  local status=ok
  "$@" > "$OUT/$name/study.log" 2>&1 || status="FAILED (exit $?)"
  local head; head=$(grep -E "^(headline|summary):" "$OUT/$name/study.log" | tail -1 | cut -d: -f2- | sed 's/^ //')
  [ -n "$head" ] || head="$(tail -1 "$OUT/$name/study.log" | cut -c1-120)"
  printf '%s\t%s\t%s\t%s\t%s\n' "study $name" "$status" "$((SECONDS - t0)) s" "$head" "" >> "$ROWS"
  {
    echo "- **$title**: \`$*\` -> \`$name/\` ($status), log \`$name/study.log\`"
  } > "$DETAILS/study_$name.md"
}

run_mission survey 900 error_m target:=barge ${MROBOT_SURVEY_ARGS:-}
run_mission search 900 info_bits env:=snr3 planner:=qlearning seed:=1 ${MROBOT_SEARCH_ARGS:-}
RATE="$TRATE" run_mission tracking 1800 error_m trial:=1 ${MROBOT_TRACKING_ARGS:-}

SEEDS=10; TSEEDS=2; VSEEDS=5; [ "$FULL" = 1 ] && { SEEDS=100; TSEEDS=10; VSEEDS=30; }
SEEDS="${MROBOT_SEEDS:-$SEEDS}"
THREADS="$(nproc)"
run_study payout "Fig. 4.5 payout vs visits" rosrun search_planner payout_table --snr-range 0.3:3:100 --passes 10 --out "$OUT/payout"
run_study search_study "Search comparison and sensitivity (Tables 4.3-4.5, Figs 4.10-4.17)" rosrun search_planner search_study --study all --seeds "$SEEDS" --threads "$THREADS" --out "$OUT/search_study"
run_study survey_study "Survey CNA comparison (ch. 3)" rosrun mrobot survey_study --seeds "$VSEEDS" --threads "$THREADS" --out "$OUT/survey_study"
run_study tracking_trials "Tracking trials 0-37, 3-UUV vs LBL (Tables 5.4/5.5)" rosrun tracking_planner tracking_trials --all --solution lbl,uuv --seeds "$TSEEDS" --threads "$THREADS" --out "$OUT/tracking_trials"

SUMMARY="$OUT/summary.md"
failed=$(awk -F'\t' '$2 != "COMPLETE" && $2 != "ok"' "$ROWS" | wc -l)
{
  echo "# mrobot results"
  echo
  echo "Generated by \`scripts/run_missions.sh\` on $(date -u +%Y-%m-%dT%H:%MZ), survey and search requested at ${RATE}x, tracking at ${TRATE}x (lockstep: the rate is a ceiling),"
  echo "commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown). $failed of $(wc -l < "$ROWS") rows failed."
  echo
  echo "| mission or study | status | duration | headline |"
  echo "|---|---|---|---|"
  # failures first, then the rest in run order
  awk -F'\t' '$2 != "COMPLETE" && $2 != "ok" {printf "| %s | **%s** | %s | %s |\n", $1, $2, $3, $4}' "$ROWS"
  awk -F'\t' '$2 == "COMPLETE" || $2 == "ok" {printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4}' "$ROWS"
  echo
  for f in survey search tracking; do [ -f "$DETAILS/$f.md" ] && cat "$DETAILS/$f.md"; done
  echo "## Batch studies"
  echo
  cat "$DETAILS"/study_*.md 2>/dev/null
} > "$SUMMARY"
rm -rf "$DETAILS" "$ROWS"
echo "main job: wrote $SUMMARY ($failed failed)"
[ "$failed" -eq 0 ]
