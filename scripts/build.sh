#!/bin/sh
# Configures and builds Vision Graph into build/ (or $VG_BUILD_DIR). Extra args go to cmake.
set -eu
cd "$(dirname "$0")/.."
BUILD_DIR=${VG_BUILD_DIR:-build}
JOBS=${VG_JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVG_WERROR=ON "$@"
cmake --build "$BUILD_DIR" -j "$JOBS"
