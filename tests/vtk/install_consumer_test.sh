#!/bin/sh
# Installs the VisionGraphVtk package from the build tree into a temporary prefix, builds a
# small external VTK application against it, and runs it off screen (under Xvfb).
#   install_consumer_test.sh BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR
set -eu
build=$1
source=$2
work=$3
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" --component VisionGraphVtk >"$work.install.log" 2>&1 ||
  { cat "$work.install.log"; exit 1; }
test -f "$work/prefix/lib/cmake/VisionGraphVtk/VisionGraphVtkConfig.cmake"
cmake -S "$source" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work.configure.log" 2>&1 ||
  { cat "$work.configure.log"; exit 1; }
cmake --build "$work/build" >"$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
xvfb-run -a -s "-screen 0 1280x1024x24" "$work/build/vg-consumer"
