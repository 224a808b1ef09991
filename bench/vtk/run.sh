#!/bin/sh
# Runs the VTK plugin latency benchmark off screen on the project's loopback DDS config.
#   bench/vtk/run.sh [BUILD_DIR] [SAMPLES]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
export CYCLONEDDS_URI="file://$here/../../config/cyclonedds-loopback.xml"
export VG_DOMAIN=${VG_DOMAIN:-71}
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$build/bench/vtk/vg_vtk_latency_bench" "${2:-300}"
