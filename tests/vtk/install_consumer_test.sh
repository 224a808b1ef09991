#!/bin/sh
# The VTK plugin as a package for someone else's application (docs/vtk.md, "Use it from any VTK
# application"): builds the plugin alone (VG_PLUGIN_ONLY, with OpenCV, Eigen, CLI11, GoogleTest
# and Google Benchmark made unfindable), installs it into a temporary prefix, extracts the
# application docs/vtk.md gives (its "consumer:" blocks) and builds it as written, as C++14
# (the package's usage requirement must raise it to C++17), then runs it off screen.
#   install_consumer_test.sh SOURCE_DIR WORK_DIR
set -eu
source=$1
work=$2
rm -rf "$work"
mkdir -p "$work/app"
step() {  # step NAME COMMAND...: runs it, showing its log only when it fails
  name=$1
  shift
  "$@" >"$work/$name.log" 2>&1 || { cat "$work/$name.log"; echo "FAILED: $name"; exit 1; }
}
step configure-plugin cmake -S "$source" -B "$work/plugin" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DVG_PLUGIN_ONLY=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
step build-plugin cmake --build "$work/plugin" -j "${VG_JOBS:-2}"
step install-plugin cmake --install "$work/plugin" --prefix "$work/prefix" --component VisionGraphVtk
echo "plugin-only build installed: $(find "$work/prefix" -type f | wc -l) files"

# The application: each fenced block after a "<!-- consumer: FILE -->" line of docs/vtk.md.
awk -v dir="$work/app" '
  /^<!-- consumer: / { file = dir "/" $3; want = 1; next }
  want && /^```/ && !inside { inside = 1; next }
  inside && /^```/ { inside = 0; want = 0; close(file); next }
  inside { print > file }
' "$source/docs/vtk.md"
for f in CMakeLists.txt main.cpp; do
  test -s "$work/app/$f" || { echo "docs/vtk.md has no consumer block for $f"; exit 1; }
done
echo "application from docs/vtk.md: $(cat "$work/app/CMakeLists.txt" "$work/app/main.cpp" | wc -l) lines"
step configure-app cmake -S "$work/app" -B "$work/app-build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_STANDARD=14 -DCMAKE_PREFIX_PATH="$work/prefix"
step build-app cmake --build "$work/app-build"
unset CYCLONEDDS_URI  # the application falls back to the installed loopback configuration
xvfb-run -a -s "-screen 0 1280x1024x24" "$work/app-build/cone-app"
