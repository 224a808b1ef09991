#!/bin/sh
# Installs every Debian 12 package Vision Graph needs to build, test and run its demo.
# Idempotent; run as root (or through sudo). Only Debian's own repositories are used.
set -eu

PACKAGES="
  build-essential cmake ninja-build pkg-config git
  cyclonedds-dev cyclonedds-tools
  libfastrtps-dev fastddsgen
  python3-rosidl ros-geometry-msgs ros-std-msgs
  libx11-dev libxtst-dev
  libopencv-dev libeigen3-dev
  libv4l-dev linux-libc-dev v4l-utils
  libvtk9-dev python3-vtk9 python3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libyaml-cpp-dev
  xvfb xauth mesa-utils
  clang libclang-rt-14-dev
  python3 iproute2 openssl
"

if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then exec sudo "$0" "$@"; fi
  echo "install-deps.sh: must run as root (apt-get install)" >&2
  exit 1
fi

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-deps.sh: all packages already installed"
  exit 0
fi

echo "install-deps.sh: installing:$missing"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
# shellcheck disable=SC2086
apt-get install -y -q --no-install-recommends $missing
