#!/bin/sh
# Lists the functions longer than N lines (default 60), longest first: "lines name file:line".
# Function extents come from Universal Ctags (Debian package universal-ctags), so a lambda is
# counted inside its enclosing function and also on its own. Tests are left out unless
# --tests is given. Usage: scripts/long-functions.sh [--tests] [N]
set -eu
cd "$(dirname "$0")/.."
tests=no
if [ "${1:-}" = "--tests" ]; then tests=yes; shift; fi
limit=${1:-60}
command -v ctags >/dev/null 2>&1 || { echo "long-functions.sh: needs universal-ctags" >&2; exit 2; }
ctags -R --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat="%{end} %{line} %N %F" \
  bench dds pointer record ros2 scenes tracker vtk_plugin tests 2>/dev/null |
  awk -v limit="$limit" -v tests="$tests" '
    tests == "no" && ($4 ~ /(^|\/)tests?\// || $4 ~ /_test\.cpp$/ || $4 ~ /fake_/) { next }
    { n = $1 - $2 + 1; if (n > limit) printf "%d %s %s:%d\n", n, $3, $4, $2 }' |
  sort -rn
