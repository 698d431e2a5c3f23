#!/usr/bin/env bash
# installs the Debian 12 packages brio needs; does nothing when all are present.
set -euo pipefail
packages=(build-essential cmake pkg-config python3 gnuplot-nox libode-dev libeigen3-dev liburdfdom-dev libtinyxml-dev libcli11-dev nlohmann-json3-dev
  # brio sweep over MPI ranks (mpirun) and its test
  libopenmpi-dev openmpi-bin
  # the libFuzzer targets (scripts/sanitizer-tests.sh): clang and its fuzzer runtime; the code rules' clang-tidy
  clang libclang-rt-14-dev clang-tidy
  # brio-view: OpenGL through GLFW and EGL with Mesa's software renderer, FreeType and DejaVu for the HUD, PNGs
  libgl-dev libegl-dev libegl-mesa0 libglx-mesa0 libgl1-mesa-dri libglfw3-dev libfreetype-dev fonts-dejavu-core libpng-dev
  # its tests and videos: a virtual X server, synthetic input, and the video encoder
  xvfb xdotool ffmpeg
  # the Python module (docs/python.md): Debian's Python with its headers, NumPy and pybind11
  python3-dev python3-numpy pybind11-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
