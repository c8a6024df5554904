#!/usr/bin/env bash
# Installs the system packages Glint needs to build and run on Debian 12 / Ubuntu:
# the Vulkan loader, Mesa lavapipe (CPU Vulkan), the Khronos validation layer,
# Debian's static shaderc/glslang/SPIRV-Tools archives (linked by .cargo/config.toml),
# and the X11 libraries + Xvfb the viewer uses. Idempotent: packages already present
# are skipped, and nothing runs apt-get when everything is installed.
set -euo pipefail

packages=(
  libvulkan1 libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools libshaderc-dev
  xvfb imagemagick
  libx11-6 libx11-xcb1 libxcursor1 libxi6 libxkbcommon-x11-0
  pkg-config cmake g++
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup.sh: all system packages present" >&2
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "setup.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
