#!/bin/sh
# The whole test suite on a fresh Debian 12 machine: installs the packages, builds with
# warnings as errors, runs every CTest test (rendering tests under Xvfb), then the threaded
# graph tests again under ThreadSanitizer, the input-handling unit tests under AddressSanitizer
# and UBSan, and the fuzz targets briefly.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
echo "== tests (build/)"
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600

echo "== ThreadSanitizer: the threaded tests again (build-tsan/)"
# Configure without VTK and benchmarks, then build only the test binaries labelled "tsan"
# (each CTest test is named after its binary).
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVG_WERROR=ON \
  -DVG_SANITIZER=thread -DVG_BUILD_VTK=OFF -DVG_BUILD_BENCH=OFF >build-tsan.log 2>&1 \
  || { tail -50 build-tsan.log; exit 1; }
tsan_targets=$(ctest --test-dir build-tsan -N -L tsan | sed -n 's/^ *Test *#[0-9]*: *//p')
if [ -z "$tsan_targets" ]; then echo "no tests labelled tsan" >&2; exit 1; fi
# shellcheck disable=SC2086
cmake --build build-tsan -j "$(nproc)" --target $tsan_targets >>build-tsan.log 2>&1 \
  || { tail -50 build-tsan.log; exit 1; }
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
  ctest --test-dir build-tsan --output-on-failure -j "$(nproc)" -L tsan --timeout 600

echo "== AddressSanitizer + UBSan: the input-handling unit tests again (build-asan/)"
# The tests labelled "asan" (the parsers' and the image, pose and DDS conversion modules'),
# without VTK and benchmarks; a UBSan finding stops the test (-fno-sanitize-recover=all, see
# cmake/VgHelpers.cmake), as does any ASan report or leak.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVG_WERROR=ON \
  "-DVG_SANITIZER=address;undefined" -DVG_BUILD_VTK=OFF -DVG_BUILD_BENCH=OFF >build-asan.log 2>&1 \
  || { tail -50 build-asan.log; exit 1; }
asan_targets=$(ctest --test-dir build-asan -N -L asan | sed -n 's/^ *Test *#[0-9]*: *//p')
if [ -z "$asan_targets" ]; then echo "no tests labelled asan" >&2; exit 1; fi
# shellcheck disable=SC2086
cmake --build build-asan -j "$(nproc)" --target $asan_targets >>build-asan.log 2>&1 \
  || { tail -50 build-asan.log; exit 1; }
ASAN_OPTIONS="detect_leaks=1 abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1" \
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L asan --timeout 600

if [ -x scripts/fuzz-smoke.sh ]; then
  echo "== fuzz smoke run"
  ./scripts/fuzz-smoke.sh
fi
