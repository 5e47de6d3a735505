#!/usr/bin/env bash
# Installs celvk's Debian 12 packages when any is missing. Idempotent: does nothing (and
# needs no network) when all are present. Works as root or through sudo; otherwise it
# prints the command to run and exits non-zero. `--list` prints the list, one per line
# (the packaging test, tests/packaging/, checks it covers every header the build includes).
# Installs use --no-install-recommends: a package whose header the build includes must be
# listed here or be a hard Depends of one that is, never only a Recommends.
set -euo pipefail

packages=(
  # toolchain
  cmake ninja-build g++ pkg-config
  # Vulkan: loader and headers, Mesa's lavapipe (software Vulkan 1.3), the Khronos
  # validation layer, GLSL -> SPIR-V compiler and the SPIR-V validator
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools glslang-dev spirv-tools
  # libraries
  libglm-dev libglfw3-dev libtinygltf-dev libtinyobjloader-dev libopenimageio-dev libpng-dev
  # animated WebP output (libwebp's WebPAnimEncoder)
  libwebp-dev
  # Xlib and MIT-SHM for the demo's software present path (apps/demo/x11_present.h);
  # XRandR, which GLFW/glfw3native.h includes (only a Recommends of libglfw3-dev)
  libx11-dev libxext-dev libxrandr-dev
  nlohmann-json3-dev
  # Dear ImGui, celvk-demo's tuning overlay (its Depends brings libstb-dev, which imgui.pc requires)
  libimgui-dev
  # tests (the celvk-demo tests run the window under Xvfb and drive it with xdotool)
  libgtest-dev xvfb xauth xdotool
  # reliability tests: clang with the ASan/UBSan/libFuzzer runtimes, llvm-symbolizer for
  # readable sanitizer reports, unshare (private mounts for the full-disk test)
  clang libclang-rt-14-dev llvm-14 util-linux
)

if [[ "${1:-}" == --list ]]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "celvk: installing missing Debian packages: ${missing[*]}" >&2
if [[ $(id -u) -eq 0 ]]; then
  run=()
elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
  run=(sudo)
else
  echo "celvk: cannot install packages without root. Run:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${run[@]}" apt-get update -q
"${run[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
