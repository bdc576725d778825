#!/usr/bin/env bash
# Installs the Debian 12 packages airclay needs, only those missing. Idempotent; safe to run every time.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # Vulkan: loader, headers, lavapipe, validation layer, glslang shader compiler
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools glslang-tools
  # window and UI
  libglfw3-dev libimgui-dev libstb-dev xvfb xauth xdotool libx11-dev
  # maths, geometry
  libglm-dev libeigen3-dev libopenmesh-dev libosd-dev
  # input devices
  libopencv-dev libhidapi-dev libopenxr-dev
  # text formats and CLI; glTF
  nlohmann-json3-dev libcli11-dev libtinygltf-dev
  # tests, benchmarks, sample meshes; CGAL for exact predicates (Booleans)
  libgtest-dev libgmock-dev libbenchmark-dev libcgal-demo libcgal-dev libgmp-dev libmpfr-dev
  # tests: a second glTF reader, and the Khronos glTF sample models
  libassimp-dev assimp-testmodels
  # fuzzing the readers (scripts/fuzz): clang's libFuzzer and sanitizers
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "airclay: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
