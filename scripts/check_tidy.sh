#!/usr/bin/env bash
# The house clang-tidy checks (.clang-tidy, Debian clang-tidy 14) over the translation units of
# the packages' code in build/compile_commands.json (scripts/build.sh writes it): src/, nodes/,
# tools/ and bench/ of every package, with the package headers they include. Tests are left
# out by default (pass a regex such as 'src/.*' to include them).
# Writes a JUnit result to build/test_results/tidy/clang_tidy.xml. Exit 0 when no check warns;
# otherwise the warnings, one line each, and exit 1.
# Usage: scripts/check_tidy.sh [--jobs N] [--log FILE] [FILE_REGEX]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$MROBOT_WS"
jobs=$(nproc)
log="$MROBOT_WS/build/last_check_tidy.log"
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --log) log="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    -*) echo "check_tidy: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
regex="${1:-src/[a-z_]+/(src|nodes|tools|bench)/.*}"
db="$MROBOT_WS/build/compile_commands.json"
[ -f "$db" ] || { echo "check_tidy: no $db (run scripts/build.sh first)" >&2; exit 2; }
command -v run-clang-tidy > /dev/null || bash "$MROBOT_WS/scripts/setup.sh"
mkdir -p "$(dirname "$log")"
run-clang-tidy -p "$MROBOT_WS/build" -quiet -j "$jobs" "$regex" > "$log" 2>&1 || true
# one line per distinct warning (a header's warning is reported once per file including it)
mapfile -t warnings < <(sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E '^/.*: (warning|error): ' | sed "s#^$MROBOT_WS/##" | sort -u)
# the translation units run-clang-tidy checked (it matches the regex with re.search)
units=$(python3 -c 'import json, re, sys
print(sum(1 for e in json.load(open(sys.argv[1])) if re.search(sys.argv[2], e["file"])))' "$db" "$regex")
failed=0
[ ${#warnings[@]} -gt 0 ] && failed=1
[ "$units" -gt 0 ] || failed=1  # clang-tidy ran on nothing: not a pass
out="$MROBOT_WS/build/test_results/tidy"
mkdir -p "$out"
{
  printf '<testsuite name="tidy" tests="1" failures="%d">' "$failed"
  printf '<testcase classname="tidy" name="clang_tidy">'
  if [ "$failed" = 1 ]; then
    printf '<failure message="%d warning(s) in %d translation units">%s</failure>' "${#warnings[@]}" "$units" \
      "$(printf '%s\n' "${warnings[@]}" | sed 's/&/\&amp;/g; s/</\&lt;/g; s/>/\&gt;/g') -- see $log"
  fi
  printf '</testcase></testsuite>\n'
} > "$out/clang_tidy.xml"
if [ "$units" -eq 0 ]; then
  echo "check_tidy: clang-tidy checked no translation unit, see $log" >&2
  exit 1
fi
if [ ${#warnings[@]} -gt 0 ]; then
  printf '%s\n' "${warnings[@]}"
  echo "check_tidy: ${#warnings[@]} warning(s) (full output: $log)"
  exit 1
fi
echo "check_tidy: clean ($units translation units)"
