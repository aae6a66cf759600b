#!/usr/bin/env bash
# The benchmark suite at its smallest size (issue 6: CI may run it there): it must run, write one
# CSV row per run with every column, a plot per case, and splice each case's table between its
# markers in a Markdown file, leaving the prose around them. Timings are not checked. The CSV goes
# into a folder that does not exist yet: the bench makes it before it runs.
# Usage: bench_smallest.sh FIBRESPH_BENCH
set -euo pipefail
bench=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '# Prose before\n\n<!-- fibresph-bench: hydrostatic begin -->\nold table\n<!-- fibresph-bench: hydrostatic end -->\n\nProse after\n' \
  > "$dir/bench.md"
"$bench" --smallest --cases poiseuille,hydrostatic,scaling --variants implicit,explicit,default,cholmod --threads 1 \
  --explicit-steps 20 --csv "$dir/tables/bench.csv" --plots "$dir/plot-" --markdown "$dir/bench.md"
header=$(head -1 "$dir/tables/bench.csv")
for column in case dimension particles steps mean_dt wall_seconds particle_steps_per_second ppe_iterations_per_step \
              viscous_iterations_per_step peak_memory_mb threads error; do
  [[ ",$header," == *",$column,"* ]] || { echo "bench.csv lacks column $column"; exit 1; }
done
rows=$(($(wc -l < "$dir/tables/bench.csv") - 1))
echo "rows: $rows"
# poiseuille implicit + explicit, hydrostatic default + cholmod, at 20 across / 16 deep; scaling
# default at 3969 and 15876 particles
[[ $rows -eq 6 ]]
# The explicit row says it was extrapolated (column 20), the implicit one not; both have an error.
awk -F, '$1 == "poiseuille" { if (($3 == "explicit") != ($20 == 1) || $17 !~ /^[0-9.e-]+$/) exit 1 }' "$dir/tables/bench.csv"
for png in "$dir/plot-poiseuille.png" "$dir/plot-hydrostatic.png" "$dir/plot-scaling.png"; do
  [[ $(stat -c %s "$png") -gt 5000 ]] || { echo "$png missing or blank"; exit 1; }
done
grep -q '^# Prose before' "$dir/bench.md" && grep -q '^Prose after' "$dir/bench.md"
! grep -q '^old table' "$dir/bench.md"
grep -q '^### hydrostatic' "$dir/bench.md" && grep -q '^### poiseuille' "$dir/bench.md"
grep -q '^!\[scaling: wall time per step against particles\](plot-scaling.png)' "$dir/bench.md"
grep -q '^Exponent p of cost per step' "$dir/bench.md"
[[ $(grep -c 'fibresph-bench: hydrostatic begin' "$dir/bench.md") -eq 1 ]]
echo "bench suite at its smallest: ok"
