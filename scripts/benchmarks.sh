#!/usr/bin/env bash
# Runs every benchmark of the workspace and the ROS missions' rate checks, and writes the raw figures to
# docs/results/benchmarks.csv (the ROS missions' CPU profiles: benchmarks_ros_cpu.csv) and the
# table docs/results/benchmarks.md (through
# scripts/make_benchmarks_md.py), with the machine, date and commit. Each Google Benchmark
# figure is the median of REPS repetitions (default 5), with its min and max.
#
# --baseline REV also builds git revision REV (in build_baseline/, its own build space) and
# runs its Google Benchmarks in the same run, interleaved with the current tree's, so the
# table shows before and after measured on one machine under the same load.
# The README's benchmark table (between its benchmarks markers) is regenerated from the CSV.
#
# Usage: scripts/benchmarks.sh [--reps N] [--no-ros] [--out DIR] [--baseline REV]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$MROBOT_WS"
REPS=5; ROS=1; OUT="$MROBOT_WS/docs/results"; BASELINE=""
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) REPS="${2:?--reps: missing value}"; shift 2 ;;
    --no-ros) ROS=0; shift ;;
    --out) OUT="${2:?--out: missing value}"; shift 2 ;;
    --baseline) BASELINE="${2:?--baseline: missing revision}"; shift 2 ;;
    *) echo "benchmarks: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ "$REPS" =~ ^[1-9][0-9]*$ ]] || { echo "benchmarks: --reps must be a positive integer (got $REPS)" >&2; exit 2; }
bash scripts/build.sh > /dev/null
mrobot_source_devel
mkdir -p "$OUT"
raw="$(mktemp -d)"
trap 'rm -rf "$raw"' EXIT
BENCHES=(search_planner/bench_payout search_planner/bench_replan tracking_planner/bench_tracking
         tracking_planner/tracking_planner_bench)
base_ws=""
if [ -n "$BASELINE" ]; then
  rev=$(git rev-parse --verify --quiet "$BASELINE^{commit}") || { echo "benchmarks: --baseline: no revision '$BASELINE'" >&2; exit 2; }
  base_ws="$MROBOT_WS/build_baseline"
  echo "benchmarks: building baseline $(git rev-parse --short "$rev") in build_baseline/ (log: build_baseline.log)"
  rm -rf "$base_ws"
  mkdir -p "$base_ws"
  git archive "$rev" | tar -x -C "$base_ws"
  # its own env: MROBOT_WS and the ccache base directory point at the baseline tree
  if ! env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 bash -c 'cd "$1" && source scripts/env.sh && bash scripts/build.sh' _ "$base_ws" \
      > "$MROBOT_WS/build_baseline.log" 2>&1; then
    tail -20 "$MROBOT_WS/build_baseline.log"
    echo "benchmarks: baseline build FAILED" >&2
    exit 1
  fi
  mkdir -p "$raw/baseline"
fi
run_bench() {  # exe json
  "$1" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=false \
    --benchmark_format=json --benchmark_out="$2" --benchmark_out_format=json > /dev/null
}
# Google Benchmark executables: package/name; with a baseline, each runs right after the
# baseline's, so both see the same machine state.
for b in "${BENCHES[@]}"; do
  exe="devel/lib/$b"
  [ -x "$exe" ] || { echo "benchmarks: $exe missing (libbenchmark-dev not found at build?)" >&2; exit 1; }
  if [ -n "$base_ws" ]; then
    if [ -x "$base_ws/devel/lib/$b" ]; then
      echo "benchmarks: baseline $b x $REPS"
      run_bench "$base_ws/devel/lib/$b" "$raw/baseline/$(basename "$b").json"
    else
      echo "benchmarks: baseline has no $b"
    fi
  fi
  echo "benchmarks: $b x $REPS"
  run_bench "$exe" "$raw/$(basename "$b").json"
done
echo "benchmarks: vehicle_sims/sim_benchmark"
devel/lib/vehicle_sims/sim_benchmark --repeats "$REPS" > "$raw/sim_benchmark.txt"
if [ "$ROS" = 1 ]; then
  # achieved sim rate of each ROS mission under lockstep (the requested rate is a ceiling), no
  # rviz, no recorder: the search on its small grid at 300x, the survey (barge) at 1000x and
  # 1500 s of tracking trial 1 at 1000x. Each writes ros_rate_<mission>_<rate>.json and the
  # CPU each node spent over the same window, ros_cpu_<mission>_<rate>.csv (-> benchmarks_ros_cpu.csv).
  export ROS_MASTER_URI="http://127.0.0.1:${MROBOT_MASTER_PORT:-11521}"
  rate_check() {  # mission rate [launch args...]
    local mission=$1 rate=$2; shift 2
    echo "benchmarks: ROS $mission mission at ${rate}x"
    roslaunch --core -p "${ROS_MASTER_URI##*:}" > /dev/null 2>&1 &
    local core=$!
    roslaunch --wait "launch/$mission.launch" rate:="$rate" "$@" > "$raw/ros_$mission.log" 2>&1 &
    local launch=$!
    python3 scripts/wait_mission.py --timeout 600 --json "$raw/ros_rate_${mission}_${rate}.json" \
      --cpu-csv "$raw/ros_cpu_${mission}_${rate}.csv" > /dev/null 2>&1 || true
    kill -INT "$launch" 2>/dev/null || true; sleep 3; kill -INT "$core" 2>/dev/null || true; wait 2>/dev/null || true
  }
  rate_check search 300 overlay:="$MROBOT_WS/test/config/search_small.yaml" \
    uuv_config:="$MROBOT_WS/test/config/search_uuv_fast.yaml"
  rate_check survey 1000 target:=barge
  rate_check tracking 1000 max_duration_s:=1500
fi
base_args=()
# the README quotes the published table only
[ "$OUT" != "$MROBOT_WS/docs/results" ] || base_args+=(--readme "$MROBOT_WS/README.md")
[ -z "$base_ws" ] || base_args+=(--baseline-raw "$raw/baseline" --baseline-commit "$(git rev-parse --short "$BASELINE")")
python3 scripts/make_benchmarks_md.py --raw "$raw" --csv "$OUT/benchmarks.csv" --md "$OUT/benchmarks.md" \
  --commit "$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD 2>/dev/null || echo +dirty)" \
  --reps "$REPS" "${base_args[@]}"
echo "benchmarks: wrote $OUT/benchmarks.csv and $OUT/benchmarks.md"
