#!/usr/bin/env bash
# Installs what seekbench needs on Debian 12 (Debian packages only) and builds it.
# Idempotent: installs only what is missing, rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config ccache git
  libeigen3-dev libyaml-cpp-dev libcli11-dev libsqlite3-dev libgtest-dev
  libmujoco-dev libmujoco-samples libqhull-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libgl-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libopencv-ml-dev libopencv-objdetect-dev libpcl-dev libompl-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "seekbench setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

cmake --preset default >/dev/null
cmake --build --preset default
