#!/bin/sh
# Builds the fuzz targets with clang (libFuzzer + AddressSanitizer + UBSan) in their own build
# dir and runs each briefly: the detectors, then every parser (scene, scenario, JSONL record,
# DDS samples, camera file, 4-DOF and 6-DOF device files, config file, image and video decoding, meshes).
# Exits 0 when no target found anything. Called by scripts/test.sh. Configures with VTK found
# (the scenario file's library and the mesh reader sit in vtk_plugin/) but builds the fuzz
# targets only, none of VTK's users. Seeds are copied from where they lie in the repository
# (shipped files, and each target's fuzz/seeds/ of test files); docs/reliability.md, "Fuzzing".
#   VG_FUZZ_SECONDS  detector run time (default 20)   VG_FUZZ_PARSER_SECONDS  each parser (8)
#   VG_FUZZ_BUILD_DIR  (default build-fuzz)   VG_FUZZ_ONLY  run only the target of this name
#   VG_FUZZ_RUNS  stop each parser, and each half of the detectors' run, after this many
#   executions instead (the long run)
#   VG_FUZZ_LEAKS=0  no LeakSanitizer (ASan and UBSan stay on): its heap scan after each input
#   that allocated costs most of the time of the video target (3x)
#   VG_FUZZ_TIMEOUT  seconds one input may take (default 10; libFuzzer counts wall-clock time,
#   so a machine shared with other builds may need more)
set -eu
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${VG_FUZZ_SECONDS:-20}
PARSER_SECONDS=${VG_FUZZ_PARSER_SECONDS:-8}
ONLY=${VG_FUZZ_ONLY:-}
TIMEOUT=${VG_FUZZ_TIMEOUT:-10}
BUILD_DIR=${VG_FUZZ_BUILD_DIR:-build-fuzz}
CC_BIN=$(command -v clang-14 || command -v clang)
CXX_BIN=$(command -v clang++-14 || command -v clang++)

echo "fuzz-smoke: configuring $BUILD_DIR with $CXX_BIN"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_CXX_COMPILER="$CXX_BIN" \
  -DVG_BUILD_FUZZ=ON -DVG_BUILD_TESTS=ON -DVG_BUILD_BENCH=OFF -DVG_BUILD_VTK=ON \
  "-DVG_SANITIZER=address;undefined" >"$BUILD_DIR.log" 2>&1 || { tail -30 "$BUILD_DIR.log"; exit 1; }
TARGETS="vg_detect_fuzz vg_scene_fuzz vg_scenario_fuzz vg_jsonl_fuzz vg_dds_wire_fuzz \
  vg_camera_file_fuzz vg_device4_fuzz vg_pattern_fuzz vg_config_fuzz vg_image_fuzz vg_video_fuzz vg_mesh_fuzz"
[ -z "$ONLY" ] || TARGETS=$ONLY
# shellcheck disable=SC2086
cmake --build "$BUILD_DIR" --target $TARGETS -j "${VG_JOBS:-$(nproc)}" >>"$BUILD_DIR.log" 2>&1 ||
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
# With VG_FUZZ_RUNS, that many executions on each instead.
HALF=$(( (SECONDS_TO_RUN + 1) / 2 ))
DETECT_LIMIT="-max_total_time=$HALF"
DETECT_SPAN="${HALF}s"
if [ -n "${VG_FUZZ_RUNS:-}" ]; then DETECT_LIMIT="-runs=$VG_FUZZ_RUNS"; DETECT_SPAN="$VG_FUZZ_RUNS executions"; fi
for isa in auto sse2; do
  [ -z "$ONLY" ] || [ "$ONLY" = vg_detect_fuzz ] || break
  echo "fuzz-smoke: running vg_detect_fuzz for $DETECT_SPAN, row scan: $isa"
  if [ "$isa" = auto ]; then unset VG_DETECT_ISA; else export VG_DETECT_ISA="$isa"; fi
  "$BUILD_DIR/tracker/detect/vg_detect_fuzz" "$DETECT_LIMIT" -max_len=4096 \
    -timeout="$TIMEOUT" -rss_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$BUILD_DIR/" \
    "$CORPUS" 2>"$BUILD_DIR/fuzz-$isa.log" ||
    { tail -60 "$BUILD_DIR/fuzz-$isa.log"; echo "fuzz-smoke: FAILED (see $BUILD_DIR/fuzz-$isa.log)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD_DIR/fuzz-$isa.log" || true
done
unset VG_DETECT_ISA

# The parsers. Inputs that name files are written to a scratch file under TMPDIR: a tmpfs when
# there is one (rewriting a file on disk costs a flush per input on ext4).
SCRATCH="$BUILD_DIR/fuzz-tmp"
[ -d /dev/shm ] && [ -w /dev/shm ] && SCRATCH=/dev/shm/vg-fuzz-$$
mkdir -p "$SCRATCH"
trap 'rm -rf "$SCRATCH"' EXIT

# fuzz_parser NAME DICT MAX_LEN [FLAG]: runs $BUILD_DIR/.../NAME on $BUILD_DIR/fuzz-corpus-NAME, which
# the caller has filled with seeds (DICT "-": none). VG_FUZZ_RUNS given: that many executions,
# else the time.
fuzz_parser() {
  name=$1
  dict=$2
  max_len=$3
  extra=${4:--print_final_stats=1}
  [ -z "$ONLY" ] || [ "$ONLY" = "$name" ] || return 0
  binary=$(find "$BUILD_DIR" -name "$name" -type f -perm -u+x | head -1)
  dict_flag=-dict="$dict"
  [ "$dict" != - ] || dict_flag=-print_final_stats=1
  limit="-max_total_time=$PARSER_SECONDS"
  [ -z "${VG_FUZZ_RUNS:-}" ] || limit="-runs=$VG_FUZZ_RUNS"
  echo "fuzz-smoke: running $name ($limit)"
  leaks=${VG_FUZZ_LEAKS:-1}
  [ "$extra" != -detect_leaks=0 ] || leaks=0
  [ "$leaks" = 1 ] || extra=-detect_leaks=0
  ASAN_OPTIONS="detect_leaks=$leaks" TMPDIR="$SCRATCH" "$binary" "$limit" -max_len="$max_len" -timeout="$TIMEOUT" -rss_limit_mb=1024 \
    "$dict_flag" "$extra" -print_final_stats=1 -artifact_prefix="$BUILD_DIR/$name-" \
    "$BUILD_DIR/fuzz-corpus-$name" 2>"$BUILD_DIR/fuzz-$name.log" ||
    { tail -60 "$BUILD_DIR/fuzz-$name.log"; echo "fuzz-smoke: FAILED (see $BUILD_DIR/fuzz-$name.log)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD_DIR/fuzz-$name.log" || true
  grep -E "DONE|Done" "$BUILD_DIR/fuzz-$name.log" | tail -1 || true
  grep -E "cov: " "$BUILD_DIR/fuzz-$name.log" | tail -1 || true
}

# seeds NAME FILES...: copies the files into NAME's corpus.
seeds() {
  corpus="$BUILD_DIR/fuzz-corpus-$1"
  shift
  mkdir -p "$corpus"
  cp "$@" "$corpus/"
}

# prefixed_seed NAME BYTE FILE: an input of a target whose byte 0 picks the file's extension
# (meshes, videos): that byte, then the file.
prefixed_seed() {
  corpus="$BUILD_DIR/fuzz-corpus-$1"
  mkdir -p "$corpus"
  { printf '%b' "\\0$2"; cat "$3"; } >"$corpus/$(basename "$3")"
}

JSON_DICT=scenes/fuzz/json.dict
YAML_DICT=tests/fuzz_support/yaml.dict
seeds vg_scene_fuzz scenes/*.json vtk_plugin/scenario/negative/broken-scene.json
fuzz_parser vg_scene_fuzz "$JSON_DICT" 8192
seeds vg_scenario_fuzz vtk_plugin/scenario/scenarios/*.json vtk_plugin/scenario/negative/*.json
fuzz_parser vg_scenario_fuzz "$JSON_DICT" 8192
RECORDS=$(find . -name '*.jsonl' -not -path './build*' -not -path './.git/*')
# shellcheck disable=SC2086
seeds vg_jsonl_fuzz $RECORDS
fuzz_parser vg_jsonl_fuzz record/fuzz/jsonl.dict 4096
# The DDS target writes its own seeds: the records' samples as CDR bodies (wire_fuzz.cpp);
# dds/fuzz/seeds/ adds the bodies of findings (a device id not UTF-8, a short XCDR2 body).
seeds vg_dds_wire_fuzz dds/fuzz/seeds/*
for record in $RECORDS; do
  [ -z "$ONLY" ] || [ "$ONLY" = vg_dds_wire_fuzz ] || break
  VG_FUZZ_SEEDS_FROM=$record VG_FUZZ_SEEDS_TO="$BUILD_DIR/fuzz-corpus-vg_dds_wire_fuzz" \
    "$BUILD_DIR/dds/vg_dds_wire_fuzz" -runs=0 "$BUILD_DIR/fuzz-corpus-vg_dds_wire_fuzz" \
    2>/dev/null || { echo "fuzz-smoke: DDS seeds from $record failed"; exit 1; }
done
fuzz_parser vg_dds_wire_fuzz - 2048  # an observation6 body is up to about 1.1 kB
seeds vg_camera_file_fuzz tracker/camera/fuzz/seeds/*
fuzz_parser vg_camera_file_fuzz "$YAML_DICT" 4096
seeds vg_device4_fuzz config/device-4dof-marked.yaml tracker/pose4/fuzz/seeds/*
fuzz_parser vg_device4_fuzz "$YAML_DICT" 4096
seeds vg_pattern_fuzz tracker/identify/fuzz/seeds/*
fuzz_parser vg_pattern_fuzz "$YAML_DICT" 4096
seeds vg_config_fuzz config/*.yaml
fuzz_parser vg_config_fuzz "$YAML_DICT" 4096
seeds vg_image_fuzz tracker/io/fuzz/seeds/* vtk_plugin/scenario/references/laser-calibration.png
fuzz_parser vg_image_fuzz - 16384
for f in tracker/io/fuzz/video-seeds/*.avi; do prefixed_seed vg_video_fuzz 000 "$f"; done
for f in tracker/io/fuzz/video-seeds/*.mp4; do prefixed_seed vg_video_fuzz 001 "$f"; done
for f in tracker/io/fuzz/video-seeds/*.mkv; do prefixed_seed vg_video_fuzz 002 "$f"; done
for f in tracker/io/fuzz/video-seeds/*.mov; do prefixed_seed vg_video_fuzz 003 "$f"; done
fuzz_parser vg_video_fuzz - 8192
for f in scenes/meshes/*.ply vtk_plugin/plugin/fuzz/seeds/*.ply; do prefixed_seed vg_mesh_fuzz 000 "$f"; done
for f in scenes/meshes/*.obj vtk_plugin/plugin/fuzz/seeds/*.obj; do prefixed_seed vg_mesh_fuzz 001 "$f"; done
for f in scenes/meshes/*.stl vtk_plugin/plugin/fuzz/seeds/*.stl; do prefixed_seed vg_mesh_fuzz 002 "$f"; done
for f in vtk_plugin/plugin/fuzz/seeds/*.vtp; do prefixed_seed vg_mesh_fuzz 003 "$f"; done
# VTK 9.1's XML reader leaks ~100-500 bytes on some broken files: not a finding here (the memory
# limit still is).
fuzz_parser vg_mesh_fuzz vtk_plugin/plugin/fuzz/mesh.dict 8192 -detect_leaks=0
echo "fuzz-smoke: no crash found"
