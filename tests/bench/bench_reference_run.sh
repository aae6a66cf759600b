#!/usr/bin/env bash
# fibresph-bench --reference-run: the casting's reference read from a finished `fibresph run`
# folder. A folder run with the level's own settings must give the level an error of zero (the
# bench's run and the folder's are the same run), and a folder of another r0, a stopped run and
# no run folder at all are refused with a message naming the folder, before anything is run.
# Usage: bench_reference_run.sh FIBRESPH FIBRESPH_BENCH SOURCE_DIR
set -euo pipefail
fibresph=$1
bench=$2
scene=$3/examples/paper/square_gap50_uhpscc1.json
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$fibresph" run "$scene" --out "$dir/ref" --threads 1 --quiet --set resolution.r0=0.01
run_bench() {
  "$bench" --cases casting --variants default --threads 1 --levels 0.01 --csv "$dir/bench.csv" --plots "$dir/plot-" "$@"
}
run_bench --reference 0.01 --reference-run "$dir/ref" > "$dir/out.txt"
# The default row's errors (columns 17 and 19: fill fraction and <|e_x|>) are round-off.
awk -F, '$1 == "casting" && $3 == "default" { found = 1; if ($17 + 0 > 1e-9 || $19 + 0 > 1e-9) exit 1 }
         END { if (!found) exit 1 }' "$dir/bench.csv"
grep -q 'read from the run folder' "$dir/out.txt"
expect_refused() {
  local pattern=$1
  shift
  if run_bench "$@" > "$dir/out.txt" 2> "$dir/err.txt"; then
    echo "accepted: $*"
    exit 1
  fi
  grep -q "$pattern" "$dir/err.txt" || { echo "no '$pattern' in:"; cat "$dir/err.txt"; exit 1; }
}
expect_refused "differs from the reference's scene in /resolution/r0" --reference 0.005 --reference-run "$dir/ref"
expect_refused "is not a run folder" --reference 0.01 --reference-run "$dir/none"
# A run stopped by a signal (SIGTERM writes its checkpoint) has not finished.
timeout -s TERM 4 "$fibresph" run "$scene" --out "$dir/stopped" --threads 1 --quiet --set resolution.r0=0.01 || true
expect_refused "has not finished" --reference 0.01 --reference-run "$dir/stopped"
echo "bench --reference-run: ok"
