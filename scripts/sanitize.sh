#!/usr/bin/env bash
# The unit tests once more under AddressSanitizer and UndefinedBehaviorSanitizer (CI runs this
# after scripts/test.sh). Builds in build-asan/ (-O1, frame pointers kept, line tables only: -g1 is
# all a report's stack needs, and compiles geometry/solid_3d.cpp in 471 s against 580 s with -g);
# any sanitizer report fails the test it happens in. Leak checking is off: Mesa's llvmpipe and
# VTK's render windows keep allocations to process exit that are not fibresph's.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs=${JOBS:-2}
# vptr is left out: CGAL's Arrangement_2 iterators downcast through its fictitious faces
# (Arrangement_2_iterators.h:340), which the vptr check reports in every 2D CGAL unit.
flags="-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
# Only what the unit tests need (the validation tests and the bench stay out of this build).
cmake --build build-asan -j"$jobs" --target fibresph fibresph-bench test_sim test_geometry test_io test_postproc test_runs
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd build-asan
if [[ -z "${DISPLAY:-}" ]] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j"$jobs" -L unit "$@"
fi
exec ctest --output-on-failure -j"$jobs" -L unit "$@"
