#!/bin/sh
# docs/vtk.md's Python script as written (its "python: cone.py" block), run against a vg-tracker
# process on the synthetic camera over loopback DDS (CYCLONEDDS_URI, VG_DOMAIN from the test).
# The script exits 0 only when it accepted samples. Run under Xvfb.
#   docs_example_test.sh SOURCE_DIR WORK_DIR PYTHON VG_TRACKER
set -eu
source=$1
work=$2
python=$3
tracker=$4
"$(dirname "$0")/extract_docs_python.sh" "$source" "$work"
test -s "$work/cone.py" || { echo "docs/vtk.md has no python block for cone.py"; exit 1; }
echo "cone.py from docs/vtk.md: $(wc -l <"$work/cone.py") lines"
"$python" "$work/cone.py" 8 &
app=$!
sleep 1  # the script's DDS reader first
"$tracker" --mode mouse6d --domain "$VG_DOMAIN" --source 'synthetic:mouse6d-lissajous?frames=180' \
  --quiet || { kill "$app"; exit 1; }
wait "$app"
