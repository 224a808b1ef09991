#!/bin/sh
# Bad scenes, meshes and scenarios, written into a fresh temporary directory, given to the
# built vg-viewer and vg-scenario: each must exit with status 2 (bad input) and name the file
# and what is wrong; none may crash (a signal), hang (the test's timeout) or print VTK's own
# messages. docs/reliability.md lists the cases.
#   bad_inputs_test.sh VG_VIEWER VG_SCENARIO SHIPPED_MESHES_DIR DDS_DOMAIN
set -u
VIEWER=$1
SCENARIO=$2
MESHES=$3
DOMAIN=$4
DIR=$(mktemp -d "${TMPDIR:-/tmp}/vg_bad_inputs.XXXXXX")
trap 'rm -rf "$DIR"' EXIT
cd "$DIR" || exit 1
failures=0
cases=0

# expect NAME PATTERN COMMAND...: exit status 2, output matching PATTERN (grep -E), and no
# "vtk" source file or "ERROR: In" line of VTK's in the output.
expect() {
  name=$1
  pattern=$2
  shift 2
  cases=$((cases + 1))
  "$@" >"$name.out" 2>&1
  status=$?
  if [ "$status" -ne 2 ] || ! grep -Eq -- "$pattern" "$name.out" ||
     grep -Eq 'ERROR: In |\.cxx' "$name.out"; then
    failures=$((failures + 1))
    echo "FAIL $name: exit status $status (want 2), output:"
    head -c 2000 "$name.out"
    echo
  else
    echo "ok   $name: $(head -c 300 "$name.out" | head -n 1)"
  fi
}

scene() {  # scene NAME OBJECTS_JSON
  printf '{"objects": [\n%s\n]}\n' "$2" >"$1.json"
}
mesh_scene() {  # mesh_scene NAME MESH_FILE
  scene "$1" "{\"name\": \"m\", \"mesh\": \"$2\"}"
}
view() {
  expect "$1" "$2" "$VIEWER" "$1.json" --offscreen --no-dds --size 160x120 --duration 0.1
}

triangle='v 0 0 0\nv 1 0 0\nv 0 1 0\n'
printf "${triangle}f 1 2 100000000\n" >oob.obj
mesh_scene obj-index-out-of-range oob.obj
view obj-index-out-of-range "oob.obj: polygons: cell 0 refers to point 99999999, the mesh has 3 points"
printf "${triangle}f 1 2 -5\n" >negative.obj
mesh_scene obj-negative-index negative.obj
view obj-negative-index "negative.obj: polygons: cell 0 refers to point -2"

ply_header() {  # ply_header FORMAT VERTICES FACES
  printf 'ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\n' "$1" "$2"
  printf 'property float z\nelement face %s\nproperty list uchar int vertex_indices\n' "$3"
  printf 'end_header\n'
}
{ ply_header ascii 3 1; printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999\n'; } >oob.ply
mesh_scene ply-index-out-of-range oob.ply
view ply-index-out-of-range "oob.ply: line 13: a face refers to vertex 99999999, the file has 3 vertices"
{ ply_header ascii 3 1; printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 -7\n'; } >negative.ply
mesh_scene ply-negative-index negative.ply
view ply-negative-index "negative.ply: line 13: a face refers to vertex -7"
{ ply_header binary_little_endian 3 1; head -c 20 /dev/zero; } >truncated.ply
mesh_scene ply-truncated-body truncated.ply
view ply-truncated-body "truncated.ply: body: the header's element counts need at least 37 bytes, the file has 20"
{ ply_header ascii 2000000000 1; printf '0 0 0\n'; } >huge.ply
mesh_scene ply-two-billion-vertices huge.ply
view ply-two-billion-vertices "huge.ply: line 3: the header claims 2000000000 vertex elements, at most 10000000"
{ printf '<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1">\n<PolyData>'
  printf '<Piece NumberOfPoints="3" NumberOfPolys="1">\n<Points><DataArray type="Float32" '
  printf 'NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray></Points>\n'
  printf '<Polys><DataArray type="Int64" Name="connectivity" format="ascii">0 1 7</DataArray>\n'
  printf '<DataArray type="Int64" Name="offsets" format="ascii">3</DataArray></Polys>\n'
  printf '</Piece></PolyData></VTKFile>\n'; } >oob.vtp
mesh_scene vtp-index-out-of-range oob.vtp
view vtp-index-out-of-range "oob.vtp: polygons: cell 0 refers to point 7, the mesh has 3 points"

# Limits of the scene format.
seq 0 99999 | sed 's/.*/{"name": "o&", "shape": "cube"},/' >objects.txt
printf '{"name": "last", "shape": "cube"}\n' >>objects.txt
scene objects-100000 "$(cat objects.txt)"
view objects-100000 "objects-100000.json:1:[0-9]+: /objects: a scene has at most 1000 objects, this one 100001"
label=$(head -c 1048576 /dev/zero | tr '\000' x)
scene label-1mb "{\"name\": \"b\", \"shape\": \"cube\", \"label\": \"$label\"}"
view label-1mb "label-1mb.json:2:[0-9]+: /objects/0/label: a label has 1048576 characters, at most 64"
scene position-1e300 '{"name": "s", "shape": "sphere", "position_m": [0, 1e300, 0]}'
view position-1e300 "position-1e300.json:2:[0-9]+: /objects/0/position_m/1: coordinates are within \+-1000 m"
scene radius-1e300 '{"name": "s", "shape": "sphere", "radius_m": 1e300}'
view radius-1e300 "radius-1e300.json:2:[0-9]+: /objects/0/radius_m: a length in metres is in \[1e-06, 1000\]"
expect scene-dev-zero "/dev/zero:0:0: not a regular file" \
  "$VIEWER" /dev/zero --offscreen --no-dds --duration 0.1
scene good '{"name": "c", "shape": "cube"}'
expect replay-dev-zero "vg-viewer: --replay /dev/zero: not a regular file of at most 256 MiB" \
  "$VIEWER" good.json --offscreen --no-dds --duration 0.1 --replay /dev/zero

# The scenario runner: a scenario's own limits, and a crashing mesh through its scene.
pose='"topic": "pose4", "device": "mouse4d", "state": "tracking", "position_m": [0.01, 0, 0.6], "roll_deg": 0, "leds": 2'
cp "$MESHES"/../lab-bench.json . && cp -r "$MESHES" .
scenario() {  # scenario NAME SCENE TIMELINE_ENTRY PATTERN
  printf '{"scene": "%s", "timeline": [\n%s\n]}\n' "$2" "$3" >"$1.json"
  expect "$1" "$4" "$SCENARIO" "$1.json" --domain "$DOMAIN"
}
scenario repeat-2-31 lab-bench.json "{$pose, \"repeat\": 2147483648}" \
  "repeat-2-31.json:2:[0-9]+: /timeline/0/repeat: repeat is a whole number in \[1, 1000\], got 2147483648"
scenario repeat-fraction lab-bench.json "{$pose, \"repeat\": 2.5}" "/timeline/0/repeat: repeat is a whole number"
scenario wait-1e12 lab-bench.json '{"wait_s": 1e12}' \
  "wait-1e12.json:2:[0-9]+: /timeline/0/wait_s: wait_s is in \[0, 60\] seconds, got 1000000000000"
scenario wait-negative lab-bench.json '{"wait_s": -1}' "/timeline/0/wait_s: wait_s is in \[0, 60\] seconds, got -1"
scenario record-dev-zero lab-bench.json '{"record": "/dev/zero"}' \
  "record-dev-zero.json:2:[0-9]+: /timeline/0/record: the record is not a regular file: /dev/zero"
scenario scene-bad-mesh obj-index-out-of-range.json "{$pose}" \
  "cannot show the scene: .*oob.obj: polygons: cell 0 refers to point 99999999"

# --screenshot: checked before the run. An input of the run is never replaced (even with
# --overwrite) and stays as it was; an existing file needs --overwrite; an unwritable path is
# refused before anything is rendered.
shot() {  # shot NAME PATTERN SCENE SCREENSHOT [FLAGS...]
  name=$1 pattern=$2 scene_file=$3 out=$4
  shift 4
  expect "$name" "$pattern" "$VIEWER" "$scene_file" --offscreen --no-dds --size 160x120 \
    --duration 0.1 --screenshot "$out" "$@"
}
scene shot-scene '{"name": "s", "shape": "sphere"}'
cp shot-scene.json shot-scene.orig
shot screenshot-is-the-scene "--screenshot shot-scene.json: is the input scene" \
  shot-scene.json shot-scene.json --overwrite
printf "${triangle}f 1 2 3\n" >tri.obj
cp tri.obj tri.orig
mesh_scene shot-mesh tri.obj
shot screenshot-is-a-mesh "--screenshot tri.obj: is the input mesh .*tri.obj" shot-mesh.json tri.obj --overwrite
for f in shot-scene.json:shot-scene.orig tri.obj:tri.orig; do
  cases=$((cases + 1))
  if ! cmp -s "${f%%:*}" "${f##*:}"; then
    failures=$((failures + 1))
    echo "FAIL ${f%%:*} was changed by --screenshot"
  fi
done
echo old >old.png
shot screenshot-exists "--screenshot old.png: exists; give --overwrite to replace it" shot-scene.json old.png
shot screenshot-unwritable "--screenshot /nonexistent-vg/s.png: the folder /nonexistent-vg does not exist" \
  shot-scene.json /nonexistent-vg/s.png
# A screenshot that cannot be written at the end (its folder replaced by a file during the run):
# exit 1 naming the file, not "screenshot: ..." and exit 0.
cases=$((cases + 1))
mkdir -p late
"$VIEWER" shot-scene.json --offscreen --no-dds --size 160x120 --duration 8 \
  --screenshot late/s.png >late.out 2>&1 &
viewer=$!
sleep 4  # past the start-up check (about 1 s here), well before the end
rm -rf late && touch late
wait "$viewer"
status=$?
if [ "$status" -ne 1 ] || ! grep -q -- "--screenshot: .*late" late.out || grep -q "^screenshot:" late.out; then
  failures=$((failures + 1))
  echo "FAIL screenshot-fails-at-the-end: exit status $status (want 1), output:"
  head -c 2000 late.out
  echo
else
  echo "ok   screenshot-fails-at-the-end: $(head -n 1 late.out)"
fi

echo "bad inputs: $((cases - failures)) of $cases cases refused as expected"
[ "$failures" -eq 0 ]
