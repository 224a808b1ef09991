#!/bin/sh
# The Python modules as installed: the VisionGraphVtk and VisionGraphVtkPython components into
# a fresh prefix, each module imported on its own by a fresh interpreter from there (their
# RPATHs find the prefix's libraries; nothing from the build tree).
#   install_test.sh CMAKE BUILD_DIR PREFIX PYTHON PYTHON_INSTALL_DIR
set -eu
cmake=$1
build=$2
prefix=$3
python=$4
rm -rf "$prefix"
for component in VisionGraphVtk VisionGraphVtkPython; do
  "$cmake" --install "$build" --component "$component" --prefix "$prefix" >/dev/null
done
site="$prefix/$5"
for module in vgvtk vgvtktesting vgvtk_unittest; do
  where=$(cd / && env -u LD_LIBRARY_PATH PYTHONPATH="$site" "$python" -c \
    "import $module; print($module.__file__)")
  case "$where" in
    "$site"/*) echo "ok   import $module: $where" ;;
    *) echo "FAIL import $module: $where, not from $site"; exit 1 ;;
  esac
done
