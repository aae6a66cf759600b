#!/usr/bin/env bash
# The first command of README.md: installs what is missing, builds, and runs the default scene
# (a 2D dam break, about 5 s of computing), then says where the ParaView files are.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/fibresph run examples/dam_break_2d.json --out runs/dam_break_2d --overwrite
echo "Open in ParaView: paraview runs/dam_break_2d/particles.pvd"
