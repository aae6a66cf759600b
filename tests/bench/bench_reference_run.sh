#!/usr/bin/env bash
# fibresph-bench --reference-run: the casting's reference read from a finished `fibresph run`
# folder, and a reference saved by --save-references read back from its file. A reference run
# with the level's own settings must give the level an error of zero (the bench's run and the
# reference are the same run), whether read from the folder or from the saved file; the peers' dam
# break's saved reference likewise; and a reference run that is still running when the bench
# starts, with --wait-for-reference. A folder or file of another r0, a stopped run, a file of
# another case, a file that is not JSON and no folder or file at all are refused with a message
# naming the folder or file, before anything is run.
# The casting is the paper's square one cut off at 0.3 s (--casting-scene), a third full: what is
# checked is how a reference is found and read, not the casting's rest (tests/validation do that).
# Usage: bench_reference_run.sh FIBRESPH FIBRESPH_BENCH SOURCE_DIR
set -euo pipefail
fibresph=$1
bench=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
scene=$dir/square_to_0.3s.json
sed 's/"end": 6.0/"end": 0.3/' "$3/examples/paper/square_gap50_uhpscc1.json" > "$scene"
grep -q '"end": 0.3' "$scene"
"$fibresph" run "$scene" --out "$dir/ref" --threads 1 --quiet --set resolution.r0=0.01
run_bench() {
  "$bench" --cases casting --casting-scene "$scene" --variants default --threads 1 --levels 0.01 --csv "$dir/bench.csv" --plots "$dir/plot-" "$@"
}
# The row of `variant` in the case's CSV has errors (columns 17 and 19) of round-off.
errors_are_round_off() {
  awk -F, -v c="$1" -v v="$2" '$1 == c && $3 == v { found = 1; if ($17 + 0 > 1e-9 || $19 + 0 > 1e-9) exit 1 }
                                END { if (!found) exit 1 }' "$dir/bench.csv"
}
run_bench --reference 0.01 --reference-run "$dir/ref" --save-references "$dir/saved" > "$dir/out.txt"
errors_are_round_off casting default
grep -q 'read from the run folder' "$dir/out.txt"
saved=$dir/saved/casting_r0_10mm.json
grep -q '"fibresph_bench_reference": 1' "$saved"
run_bench --reference 0.01 --reference-run "$saved" > "$dir/out.txt"
errors_are_round_off casting default
grep -q "saved reference $saved" "$dir/out.txt"
# --wait-for-reference: the reference run is held (SIGSTOP) until the bench, its sweep done, says
# it is waiting for it, then let go; the bench takes it once it has finished.
"$fibresph" run "$scene" --out "$dir/running" --threads 1 --quiet --set resolution.r0=0.01 &
running=$!
until [[ -f "$dir/running/metrics.csv" ]]; do sleep 0.1; done
kill -STOP "$running"
run_bench --reference 0.01 --reference-run "$dir/running" --wait-for-reference > "$dir/out.txt" &
benching=$!
until grep -q "waiting for the reference run" "$dir/out.txt" || ! kill -0 "$benching" 2>/dev/null; do sleep 0.5; done
kill -CONT "$running"
wait "$benching"
wait "$running"
errors_are_round_off casting default
# The peers' dam break: its reference saved, then read back (the amg_one_sweep_alpha0.1 variant is the reference's settings).
"$bench" --cases peer_dam_break --variants amg_one_sweep_alpha0.1 --threads 1 --levels 0.0948 --reference 0.0948 \
  --csv "$dir/bench.csv" --plots "$dir/plot-" --save-references "$dir/saved" > "$dir/out.txt"
"$bench" --cases peer_dam_break --variants amg_one_sweep_alpha0.1 --threads 1 --levels 0.0948 --reference 0.0948 \
  --csv "$dir/bench.csv" --plots "$dir/plot-" --reference-run "$dir/saved/peer_dam_break_r0_94.8mm.json" > "$dir/out.txt"
errors_are_round_off peer_dam_break amg_one_sweep_alpha0.1
# A saved reference whose viscous tolerance is tighter than the bench's serves (the same answer,
# closer); a looser one is refused.
peer_saved=$dir/saved/peer_dam_break_r0_94.8mm.json
sed '/"viscosity": {/,/"tolerance"/ s/"tolerance": [-+.0-9e]*/"tolerance": 1e-09/' "$peer_saved" > "$dir/tighter.json"
grep -q '"tolerance": 1e-09' "$dir/tighter.json"
"$bench" --cases peer_dam_break --variants amg_one_sweep_alpha0.1 --threads 1 --levels 0.0948 --reference 0.0948 \
  --csv "$dir/bench.csv" --plots "$dir/plot-" --reference-run "$dir/tighter.json" > "$dir/out.txt"
errors_are_round_off peer_dam_break amg_one_sweep_alpha0.1
sed '/"viscosity": {/,/"tolerance"/ s/"tolerance": [-+.0-9e]*/"tolerance": 0.001/' "$peer_saved" > "$dir/looser.json"
if "$bench" --cases peer_dam_break --variants amg_one_sweep_alpha0.1 --threads 1 --levels 0.0948 --reference 0.0948 \
  --csv "$dir/bench.csv" --plots "$dir/plot-" --reference-run "$dir/looser.json" > "$dir/out.txt" 2> "$dir/err.txt"; then
  echo "accepted a reference with a looser viscous tolerance"
  exit 1
fi
grep -q "differs from the reference's scene in /viscosity/tolerance" "$dir/err.txt" || { cat "$dir/err.txt"; exit 1; }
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
expect_refused "differs from the reference's scene in /resolution/r0" --reference 0.005 --reference-run "$saved"
expect_refused "is neither a run folder nor a saved reference file" --reference 0.01 --reference-run "$dir/none"
mkdir "$dir/empty"
expect_refused "is not a run folder" --reference 0.01 --reference-run "$dir/empty"
sed 's/"case": "casting"/"case": "peer_dam_break"/' "$saved" > "$dir/other_case.json"
expect_refused "is for case 'peer_dam_break', which is not run" --reference 0.01 --reference-run "$dir/other_case.json"
head -c 200 "$saved" > "$dir/truncated.json"
expect_refused "is not a saved reference\|is not JSON" --reference 0.01 --reference-run "$dir/truncated.json"
# A run stopped by a signal (SIGTERM writes its checkpoint) has not finished: stopped once it has
# written a step (metrics.csv is written line by line, unbuffered).
"$fibresph" run "$scene" --out "$dir/stopped" --threads 1 --quiet --set resolution.r0=0.01 &
stopped=$!
until [[ -f "$dir/stopped/metrics.csv" ]] && (($(wc -l < "$dir/stopped/metrics.csv") > 1)); do sleep 0.1; done
kill -TERM "$stopped"
wait "$stopped" || true
expect_refused "has not finished" --reference 0.01 --reference-run "$dir/stopped"
# Output places that cannot be written are refused before anything runs, not after the sweep.
expect_refused "no such file" --reference 0.01 --reference-run "$saved" --markdown "$dir/none.md"
expect_refused "cannot make the folder" --reference 0.01 --reference-run "$saved" --save-references "$scene"
expect_refused "casting-scene $dir/none.json: no such file" --reference 0.01 --reference-run "$saved" --casting-scene "$dir/none.json"
echo "bench --reference-run: ok"
