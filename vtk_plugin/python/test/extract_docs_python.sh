#!/bin/sh
# Writes each "<!-- python: NAME -->" block of docs/vtk.md to WORK_DIR/NAME, as written.
#   extract_docs_python.sh SOURCE_DIR WORK_DIR
set -eu
rm -rf "$2"
mkdir -p "$2"
awk -v dir="$2" '
  /^<!-- python: / { file = dir "/" $3; want = 1; next }
  want && /^```/ && !inside { inside = 1; next }
  inside && /^```/ { inside = 0; want = 0; close(file); next }
  inside { print > file }
' "$1/docs/vtk.md"
