#!/bin/sh
# docs/vtk.md's unittest example as written (its "python: test_cube_app.py" block): run
# in-process, then over loopback DDS (VG_TEST_DOMAIN, CYCLONEDDS_URI from the test). Under Xvfb.
#   docs_unittest_test.sh SOURCE_DIR WORK_DIR PYTHON
set -eu
"$(dirname "$0")/extract_docs_python.sh" "$1" "$2"
test -s "$2/test_cube_app.py" || { echo "docs/vtk.md has no python block for test_cube_app.py"; exit 1; }
echo "test_cube_app.py from docs/vtk.md: $(wc -l <"$2/test_cube_app.py") lines"
cd "$2"
domain=$VG_TEST_DOMAIN
echo "in-process:"
env -u VG_TEST_DOMAIN "$3" -m unittest -v test_cube_app
echo "over DDS, domain $domain:"
VG_TEST_DOMAIN=$domain "$3" -m unittest -v test_cube_app
