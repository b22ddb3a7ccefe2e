#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need, only those
# that are missing (docs/dependencies.md says why each is there).
set -euo pipefail
packages=(cmake make g++ python3 flex bison catch2 nlohmann-json3-dev
          glslang-dev glslang-tools spirv-tools llvm-14-tools clang
          libosmesa6-dev libstb-dev libtinyobjloader-dev libcairo2-dev pkg-config
          libfmt-dev ninja-build pybind11-dev python3-dev qt6-base-dev libgl-dev xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "install-dependencies: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
