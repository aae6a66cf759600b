#!/usr/bin/env bash
# ParaView is the real client of fibresph's files: a coarse casting run with fibres, opened by
# postproc/paraview/open_run.py under pvbatch, must give a screenshot. Usage:
#   paraview_open_run.sh FIBRESPH_BINARY SOURCE_DIR PVBATCH PARAVIEW_PYTHON_DIR
set -euo pipefail
binary=$1 source=$2 pvbatch=$3 pythonpath=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$binary" run "$source/examples/paper/square_gap50_uhpscc1.json" --out "$dir/run" --threads 1 --quiet \
  --set resolution.r0=0.01 --set time.end=0.4 --set output.interval=0.1
command=(env PYTHONPATH="$pythonpath" "$pvbatch" "$source/postproc/paraview/open_run.py" "$dir/run"
         --screenshot "$dir/shot.png" --size 640x400)
if [[ -n "${DISPLAY:-}" ]]; then "${command[@]}"; else xvfb-run -a "${command[@]}"; fi
size=$(stat -c %s "$dir/shot.png")
echo "screenshot: $size bytes"
[[ $size -gt 5000 ]]
