#!/bin/sh
# The main job (README): installs the packages, builds, then runs vg-tracker on the built-in
# synthetic camera (the three devices of config/demo.yaml, each its own graph) publishing over
# DDS on the loopback interface, while vg-echo, a second process, prints every sample it
# receives and two vg-viewer processes render the VTK scenes off screen (under Xvfb) driven by
# the same samples: the lab bench (6-DOF manipulation, 4-DOF navigation) and the presentation
# screen (laser selection). Outputs in out/demo/: record.jsonl (the tracker's JSONL record),
# echo.jsonl (what vg-echo received), tracker.log (status lines), preview-*.png (the tracker's
# preview), viewer-lab-bench.png and viewer-presentation.png (the scenes a second before the
# tracker stops, with the status overlay), viewer-*.log, summary.txt.
# VG_DEMO_SECONDS (default 8) sets the duration, VG_DOMAIN (default 42) the DDS domain,
# VG_BUILD_DIR (default build) the build, VG_DEMO_OUT (default out/demo) the outputs' folder;
# VG_DEMO_NO_BUILD=1 skips install and build.
set -eu
cd "$(dirname "$0")/.."
if [ "${VG_DEMO_NO_BUILD:-0}" != 1 ]; then
  ./scripts/install-deps.sh
  ./scripts/build.sh
fi

BUILD=${VG_BUILD_DIR:-build}
OUT=${VG_DEMO_OUT:-out/demo}
SECONDS_TO_RUN=${VG_DEMO_SECONDS:-8}
DOMAIN=${VG_DOMAIN:-42}
export CYCLONEDDS_URI="file://$(pwd)/config/cyclonedds-loopback.xml"
mkdir -p "$OUT"
# The demo's own files only: VG_DEMO_OUT may name a folder that holds other things.
rm -f "$OUT/summary.txt" "$OUT/record.jsonl" "$OUT/echo.jsonl" "$OUT/echo.log" "$OUT/tracker.log" \
  "$OUT"/preview-*.png "$OUT"/viewer-*.png "$OUT"/viewer-*.log

echo "== demo: vg-echo listening on DDS domain $DOMAIN (loopback)"
"$BUILD/tracker/app/vg-echo" --domain "$DOMAIN" --duration $((SECONDS_TO_RUN + 4)) \
  >"$OUT/echo.jsonl" 2>"$OUT/echo.log" &
ECHO_PID=$!

VIEWER="$BUILD/vtk_plugin/viewer/vg-viewer"
VIEWER_PIDS=""
if [ -x "$VIEWER" ]; then
  for scene in lab-bench presentation-screen; do
    name=$scene; extra=""
    [ "$scene" = presentation-screen ] && name=presentation
    # The 4-DOF demo device walks the thesis's grid from 0.5 to 1.5 m: as a fly-navigation
    # input it would carry the camera away from the bench, so the demo's bench leaves it off.
    [ "$scene" = lab-bench ] && extra="--interaction config/demo-lab-bench-interaction.json"
    # The viewers start 2 s before the tracker and stop (screenshot, final state) about a
    # second before it does, so the pictures show the devices live, not "lost" after the end.
    echo "== demo: vg-viewer rendering scenes/$scene.json off screen (Xvfb), DDS domain $DOMAIN"
    xvfb-run -a -s "-screen 0 1280x1024x24" "$VIEWER" "scenes/$scene.json" --offscreen \
      --size 800x600 --domain "$DOMAIN" --duration "$SECONDS_TO_RUN" \
      --screenshot "$OUT/viewer-$name.png" $extra >"$OUT/viewer-$name.log" 2>&1 &
    VIEWER_PIDS="$VIEWER_PIDS $!"
  done
else
  echo "demo: $VIEWER not built (VG_BUILD_VTK=OFF?): no rendering" >&2
fi
sleep 2

echo "== demo: vg-tracker for ${SECONDS_TO_RUN}s (config/demo.yaml: mouse6d, mouse4d, laser)"
set +e
"$BUILD/tracker/app/vg-tracker" --config config/demo.yaml --domain "$DOMAIN" \
  --duration "$SECONDS_TO_RUN" --record "$OUT/record.jsonl" \
  --preview-dump "$OUT/preview.png" 2>&1 | tee "$OUT/tracker.log"
TRACKER_RC=$?
set -e
sleep 1
kill -INT "$ECHO_PID" 2>/dev/null || true
wait "$ECHO_PID" || true
VIEWER_RC=0
for pid in $VIEWER_PIDS; do wait "$pid" || VIEWER_RC=1; done

count() { grep -c "\"topic\":\"$1\"" "$2" || true; }
# Capture -> received by vg-echo in another process (received_ns - stamp_ns; one monotonic clock
# on this host): median, 90th percentile and maximum in milliseconds.
latency() {
  grep "\"topic\":\"$1\"" "$OUT/echo.jsonl" | awk '
    { r = s = ""
      if (match($0, /"received_ns":[0-9]+/)) r = substr($0, RSTART + 14, RLENGTH - 14)
      if (match($0, /"stamp_ns":[0-9]+/)) s = substr($0, RSTART + 11, RLENGTH - 11)
      if (r != "" && s != "") printf "%.3f\n", (r - s) / 1e6 }' | sort -n | awk '
    { v[NR] = $1 }
    END { if (NR == 0) { print "no samples"; exit }
          printf "median %.2f ms, p90 %.2f ms, max %.2f ms (%d samples)\n",
                 v[int((NR + 1) / 2)], v[int(NR * 0.9 + 0.999)], v[NR], NR }'
}
# The laser's clicks: its trigger presses in the record (the tracker's dwell and blink clicks,
# docs/device.md), each with how it came (blink: the spot was gone on the frame before; dwell:
# it was held), the cursor on that frame and the presentation screen's button under it
# (scenes/presentation-screen.json: prev, play, stop, next, 160 x 96 screen px each, centres
# x = 224, 416, 608, 800 at y = 640). A frame's trigger comes after its cursor in the record,
# but the press is matched to the cursor of its frame in either order.
laser_clicks() {
  awk '
    function num(key,   m) { if (!match($0, "\"" key "\":[-0-9.e]+")) return ""
                             m = substr($0, RSTART, RLENGTH); sub(/^[^:]*:/, "", m); return m }
    function report(frame, was_visible, x, y,   button, i) {
      button = "no button"
      if (x != "" && y >= 592 && y <= 688)
        for (i = 0; i < 4; ++i) if (x >= 144 + 192 * i && x <= 304 + 192 * i)
          button = "button-" (i == 0 ? "prev" : i == 1 ? "play" : i == 2 ? "stop" : "next")
      printf "%s%s at frame %s on %s (%.0f, %.0f)", (n++ ? "; " : ""),
             was_visible ? "dwell" : "blink", frame, button, x, y
    }
    !/"device":"laser"/ { next }
    /"topic":"cursor"/ {
      before = visible
      frame = num("frame"); visible = ($0 ~ /"visible":true/); x = ""; y = ""
      if (match($0, /"screen_px":\[[-0-9.e]+,[-0-9.e]+\]/)) {
        p = substr($0, RSTART + 13, RLENGTH - 14); split(p, xy, ","); x = xy[1]; y = xy[2]
      }
      if (pending != "" && frame == pending) { report(pending, before, x, y); pending = "" }
      next
    }
    /"topic":"trigger"/ && /"pressed":true/ {
      if (num("frame") == frame) report(frame, before, x, y); else pending = num("frame")
    }
    END { if (n == 0) printf "none"; printf "\n" }' "$1"
}
{
  echo "Vision Graph demo, $(date -u +%Y-%m-%dT%H:%M:%SZ), ${SECONDS_TO_RUN}s, DDS domain $DOMAIN"
  echo "vg-tracker exit code: $TRACKER_RC"
  printf '%-8s %10s %10s\n' topic recorded received
  for t in pose6 pose4 trigger cursor screen status; do
    printf '%-8s %10s %10s\n' "$t" "$(count "$t" "$OUT/record.jsonl")" "$(count "$t" "$OUT/echo.jsonl")"
  done
  echo "(pose6, pose4, cursor: best effort, keep last 1 per device (docs/design.md 5): a sample the"
  echo " next one replaces before the reader takes it is not delivered, by design; trigger, screen"
  echo " and status are reliable)"
  echo "tracking samples: pose6 $(grep '"topic":"pose6"' "$OUT/record.jsonl" | grep -c '"state":"tracking"' || true)," \
       "pose4 $(grep '"topic":"pose4"' "$OUT/record.jsonl" | grep -c '"state":"tracking"' || true)," \
       "visible cursor $(grep '"topic":"cursor"' "$OUT/record.jsonl" | grep -c '"visible":true' || true)"
  echo "capture -> received by vg-echo (another process, loopback DDS):"
  for t in pose6 pose4 cursor; do printf '  %-7s %s\n' "$t" "$(latency "$t")"; done
  for v in lab-bench presentation; do
    [ -f "$OUT/viewer-$v.log" ] || continue
    echo "viewer $v at its end (roles, then samples taken):"
    sed -n '/^screenshot: /,$p' "$OUT/viewer-$v.log" | sed '1d; s/^/  /'
  done
  echo "laser clicks (the tracker's dwell and blink clicks, vg/trigger of device laser):"
  echo "  $(laser_clicks "$OUT/record.jsonl")"
  echo "last status lines:"
  grep '^\[' "$OUT/tracker.log" | tail -3
} >"$OUT/summary.txt"
cat "$OUT/summary.txt"

RECEIVED=$(grep -c '"topic":"pose6"' "$OUT/echo.jsonl" || true)
if [ "$TRACKER_RC" -ne 0 ] || [ "$RECEIVED" -eq 0 ] || [ "$VIEWER_RC" -ne 0 ]; then
  echo "demo: FAILED (tracker exit $TRACKER_RC, $RECEIVED pose6 samples received, viewer $VIEWER_RC)" >&2
  exit 1
fi
echo "demo: OK, outputs in $OUT/"
