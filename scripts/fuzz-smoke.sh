#!/bin/sh
# Builds the fuzz targets with clang (libFuzzer + AddressSanitizer + UBSan) in their own build
# dir and runs each briefly: the detectors, the scene loader and the scenario file. Exits 0 when
# no crash was found. Called by scripts/test.sh. Configures with VTK found (the scenario file's
# library sits in vtk_plugin/) but builds the three fuzz targets only, none of VTK's users.
#   VG_FUZZ_SECONDS  detector run time (default 30)   VG_FUZZ_PARSER_SECONDS  each parser (20)
#   VG_FUZZ_BUILD_DIR  (default build-fuzz)
set -eu
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${VG_FUZZ_SECONDS:-30}
PARSER_SECONDS=${VG_FUZZ_PARSER_SECONDS:-20}
BUILD_DIR=${VG_FUZZ_BUILD_DIR:-build-fuzz}
CC_BIN=$(command -v clang-14 || command -v clang)
CXX_BIN=$(command -v clang++-14 || command -v clang++)

echo "fuzz-smoke: configuring $BUILD_DIR with $CXX_BIN"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_CXX_COMPILER="$CXX_BIN" \
  -DVG_BUILD_FUZZ=ON -DVG_BUILD_TESTS=ON -DVG_BUILD_BENCH=OFF -DVG_BUILD_VTK=ON \
  "-DVG_SANITIZER=address;undefined" >"$BUILD_DIR.log" 2>&1 || { tail -30 "$BUILD_DIR.log"; exit 1; }
cmake --build "$BUILD_DIR" --target vg_detect_fuzz vg_scene_fuzz vg_scenario_fuzz -j "${VG_JOBS:-$(nproc)}" >>"$BUILD_DIR.log" 2>&1 ||
  { tail -30 "$BUILD_DIR.log"; exit 1; }

CORPUS="$BUILD_DIR/fuzz-corpus"
mkdir -p "$CORPUS"
# Seeds: a small grey frame with a bright square, a 16-bit frame, an empty one.
printf '\040\030\000\144\000\000\010\001\020\020' >"$CORPUS/seed-empty-payload"
{ printf '\040\030\000\144\002\000\010\001\024\024'; head -c 768 /dev/zero | tr '\000' '\012';
  head -c 64 /dev/zero | tr '\000' '\377'; } >"$CORPUS/seed-grey"
{ printf '\020\020\004\100\000\013\004\002\010\010'; head -c 600 /dev/urandom; } >"$CORPUS/seed-16bit"

# Half the time on the row scan this CPU's widest instruction set picks, half on SSE2 (the
# x86-64 baseline every machine has), so the fallback path is fuzzed too (VG_DETECT_ISA).
HALF=$(( (SECONDS_TO_RUN + 1) / 2 ))
for isa in auto sse2; do
  echo "fuzz-smoke: running vg_detect_fuzz for ${HALF}s, row scan: $isa"
  if [ "$isa" = auto ]; then unset VG_DETECT_ISA; else export VG_DETECT_ISA="$isa"; fi
  "$BUILD_DIR/tracker/detect/vg_detect_fuzz" -max_total_time="$HALF" -max_len=4096 \
    -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$BUILD_DIR/" \
    "$CORPUS" 2>"$BUILD_DIR/fuzz-$isa.log" ||
    { tail -60 "$BUILD_DIR/fuzz-$isa.log"; echo "fuzz-smoke: FAILED (see $BUILD_DIR/fuzz-$isa.log)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD_DIR/fuzz-$isa.log" || true
done
unset VG_DETECT_ISA

# The JSON parsers, seeded with the shipped scenes and scenarios, with the formats' keys as a
# dictionary. Inputs up to 8 KiB (the shipped files are at most 4 KiB).
fuzz_parser() {  # fuzz_parser NAME BINARY SEED_FILES...
  name=$1
  binary=$2
  shift 2
  corpus="$BUILD_DIR/fuzz-corpus-$name"
  mkdir -p "$corpus"
  cp "$@" "$corpus/"
  mkdir -p "$BUILD_DIR/fuzz-tmp"  # the scenario target writes its inputs there
  echo "fuzz-smoke: running $(basename "$binary") for ${PARSER_SECONDS}s"
  TMPDIR="$BUILD_DIR/fuzz-tmp" "$binary" -max_total_time="$PARSER_SECONDS" -max_len=8192 -timeout=10 -rss_limit_mb=1024 \
    -dict=scenes/fuzz/json.dict -print_final_stats=1 -artifact_prefix="$BUILD_DIR/" \
    "$corpus" 2>"$BUILD_DIR/fuzz-$name.log" ||
    { tail -60 "$BUILD_DIR/fuzz-$name.log"; echo "fuzz-smoke: FAILED (see $BUILD_DIR/fuzz-$name.log)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD_DIR/fuzz-$name.log" || true
  grep -E "DONE" "$BUILD_DIR/fuzz-$name.log" | tail -1 || true
}
fuzz_parser scene "$BUILD_DIR/scenes/vg_scene_fuzz" scenes/*.json vtk_plugin/scenario/negative/broken-scene.json
fuzz_parser scenario "$BUILD_DIR/vtk_plugin/scenario/vg_scenario_fuzz" \
  vtk_plugin/scenario/scenarios/*.json vtk_plugin/scenario/negative/*.json
echo "fuzz-smoke: no crash found"
