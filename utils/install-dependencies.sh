#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need, only those
# that are missing (docs/dependencies.md says why each is there).
set -euo pipefail
packages=(cmake make g++ python3 flex bison catch2 nlohmann-json3-dev
          glslang-dev glslang-tools spirv-tools llvm-14-tools clang
          libosmesa6-dev libstb-dev libtinyobjloader-dev libcairo2-dev pkg-config
          libfmt-dev ninja-build pybind11-dev python3-dev qt6-base-dev libgl-dev xvfb xauth
          spirv-cross chromium nodejs godot3 libceres-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-dependencies: all ${#packages[@]} packages are installed"
else
  echo "install-dependencies: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi
# The web viewer's and the browser tests' npm packages (web/package.json),
# at the versions web/package-lock.json records; only when they changed.
web="$(dirname "$0")/../web"
if [ -f "$web/package-lock.json" ] && command -v npm >/dev/null; then
  if ! cmp -s "$web/package-lock.json" "$web/node_modules/.installed-lock.json" 2>/dev/null; then
    echo "install-dependencies: npm ci in web/"
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error &&
       cp package-lock.json node_modules/.installed-lock.json)
  fi
fi
