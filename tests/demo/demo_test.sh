#!/bin/sh
# Runs scripts/demo.sh on an existing build and checks what its summary says (README, "Set up"):
# every topic the tracker recorded reached vg-echo (the reliable ones all of their samples), the
# lab bench's 6-DOF press moved the blue sphere, the tracker's dwell click fell on "play" and its
# blink click on "next", and the presentation viewer ended with "next" selected.
# Usage: demo_test.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -eu
SRC=$1 BUILD=$2 OUT=$3
fail() { echo "vg_demo_test: FAILED: $*" >&2; exit 1; }

VG_DEMO_NO_BUILD=1 VG_BUILD_DIR="$BUILD" VG_DEMO_OUT="$OUT" "$SRC/scripts/demo.sh" >"$OUT.log" 2>&1 ||
  { tail -40 "$OUT.log"; fail "scripts/demo.sh exited non-zero (log: $OUT.log)"; }
S="$OUT/summary.txt"
[ -s "$S" ] || fail "no $S"
cat "$S"

grep -q '^vg-tracker exit code: 0$' "$S" || fail "the tracker did not exit 0"
for t in pose6 pose4 cursor trigger screen status; do
  line=$(grep "^$t " "$S") || fail "no $t row in the summary"
  set -- $line
  [ "$2" -gt 0 ] || fail "$t: nothing recorded"
  [ "$3" -gt 0 ] || fail "$t: nothing received by vg-echo"
  case $t in trigger | screen) [ "$2" -eq "$3" ] || fail "$t: $2 recorded, $3 received (reliable)" ;; esac
done
sed -n '/^viewer lab-bench/,/^viewer presentation/p' "$S" | grep -Eq 'objects moved: .*blue-sphere [1-9]' ||
  fail "the lab bench's blue sphere was not moved by the 6-DOF grab"
sed -n '/^viewer presentation/,/^laser clicks/p' "$S" | grep -q 'selected: button-next;' ||
  fail "the presentation viewer did not end with button-next selected"
clicks=$(sed -n '/^laser clicks/{n;p}' "$S")
echo "$clicks" | grep -Eq 'dwell at frame [0-9]+ on button-play' || fail "no dwell click on play: $clicks"
echo "$clicks" | grep -Eq 'blink at frame [0-9]+ on button-next' || fail "no blink click on next: $clicks"
for f in viewer-lab-bench.png viewer-presentation.png preview-mouse6d.png preview-mouse4d.png preview-laser.png; do
  [ -s "$OUT/$f" ] || fail "no $f"
done
echo "vg_demo_test: OK"
