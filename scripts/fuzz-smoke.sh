#!/bin/sh
# Builds the detector fuzz target with clang (libFuzzer + AddressSanitizer + UBSan) in its own
# build dir and runs it briefly. Exits 0 when no crash was found. Called by scripts/test.sh.
# Configures like the ThreadSanitizer build (no VTK, no bench) and builds one target only.
#   VG_FUZZ_SECONDS  run time (default 30)      VG_FUZZ_BUILD_DIR  (default build-fuzz)
set -eu
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${VG_FUZZ_SECONDS:-30}
BUILD_DIR=${VG_FUZZ_BUILD_DIR:-build-fuzz}
CC_BIN=$(command -v clang-14 || command -v clang)
CXX_BIN=$(command -v clang++-14 || command -v clang++)

echo "fuzz-smoke: configuring $BUILD_DIR with $CXX_BIN"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_CXX_COMPILER="$CXX_BIN" \
  -DVG_BUILD_FUZZ=ON -DVG_BUILD_TESTS=ON -DVG_BUILD_BENCH=OFF -DVG_BUILD_VTK=OFF \
  "-DVG_SANITIZER=address;undefined" >"$BUILD_DIR.log" 2>&1 || { tail -30 "$BUILD_DIR.log"; exit 1; }
cmake --build "$BUILD_DIR" --target vg_detect_fuzz -j "${VG_JOBS:-$(nproc)}" >>"$BUILD_DIR.log" 2>&1 ||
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
echo "fuzz-smoke: no crash found"
