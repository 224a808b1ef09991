#!/bin/sh
# Builds and runs the DDS latency benchmark: vg_dds one-way pose latency to another process
# next to ddsperf, on the project's loopback configuration.
#   bench/dds/run-latency.sh [BUILD_DIR] [-- benchmark options, e.g. --rounds 3]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
if [ ! -f "$build/build.ninja" ] && [ ! -f "$build/Makefile" ]; then
  cmake -S "$root" -B "$build" -G Ninja
fi
cmake --build "$build" --target vg_dds_latency -j2
export CYCLONEDDS_URI="file://$root/config/cyclonedds-loopback.xml"
exec "$build/bench/dds/vg_dds_latency" "$@"
