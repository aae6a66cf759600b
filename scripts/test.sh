#!/usr/bin/env bash
# The second command of README.md (and what CI runs): installs what is missing, builds, and runs
# the whole test suite (unit and validation) under ctest, inside a virtual X server when one is
# needed for rendering tests.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
cd build
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j"${JOBS:-2}" "$@"
fi
exec ctest --output-on-failure -j"${JOBS:-2}" "$@"
