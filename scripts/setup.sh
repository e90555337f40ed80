#!/usr/bin/env bash
# Installs every Debian package STAR-RT needs. Idempotent; quiet when all is there.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  libopencv-dev libtorch-dev libsdl2-dev libcairo2-dev
  libx11-dev libxext-dev libxtst-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool x11-utils ffmpeg python3-matplotlib
  chromium fonts-liberation libgl1-mesa-dri  # the last two are chromium's recommends, kept explicit
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
