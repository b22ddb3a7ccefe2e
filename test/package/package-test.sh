#!/bin/sh
# Installs the built tree into a temporary prefix, then builds this folder's
# consumer project against it with Ninja and with Make; the tools must run
# from the prefix alone, and touching one .brdf must rebuild only what
# depends on it.
#   package-test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -eu
build=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

# The tools from the prefix, with nothing of the build tree on the path.
env -i PATH=/usr/bin:/bin "$prefix/bin/brdf-emit" --target=cpp -O2 "$prefix/share/brdfc/examples/ggx.brdf" > "$work/ggx.h"
grep -q "namespace brdf" "$work/ggx.h"
env -i PATH=/usr/bin:/bin "$prefix/bin/brdf-opt" --version

# pkg-config finds the library and its headers.
PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name brdfc.pc)")
export PKG_CONFIG_PATH
printf '#include <brdfc/Compiler.h>\nint main() { return brdfc::Compiler().targets().empty(); }\n' > "$work/pc.cpp"
# shellcheck disable=SC2046
c++ "$work/pc.cpp" -o "$work/pc" $(pkg-config --cflags --libs brdfc) -Wl,-rpath,"$(pkg-config --variable=libdir brdfc)"
"$work/pc"
echo "pkg-config: ok"

mtime() { stat -c %Y.%y "$1"; }
for generator in Ninja "Unix Makefiles"; do
  dir=$work/$(echo "$generator" | tr ' ' '_')
  mkdir -p "$dir"
  cp -r "$source/test/package" "$dir/src" # touched below: a copy, not the repository's
  cmake -S "$dir/src" -B "$dir/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" > "$dir/configure.log"
  cmake --build "$dir/build" > "$dir/build.log"
  "$dir/build/consumer"
  shaders=$dir/build/brdf-shaders objects=$dir/build/CMakeFiles/consumer.dir
  before_header=$(mtime "$shaders/glossy.h") before_frag=$(mtime "$shaders/glossy.frag")
  before_object=$(mtime "$objects/glossy.cpp.o") before_lambert=$(mtime "$objects/lambert.cpp.o")
  sleep 1
  touch "$dir/src/lambert.brdf"
  cmake --build "$dir/build" > "$dir/rebuild.log"
  [ "$(mtime "$shaders/glossy.h")" = "$before_header" ] || { echo "$generator: glossy.h was regenerated"; exit 1; }
  [ "$(mtime "$shaders/glossy.frag")" = "$before_frag" ] || { echo "$generator: glossy.frag was regenerated"; exit 1; }
  [ "$(mtime "$objects/glossy.cpp.o")" = "$before_object" ] || { echo "$generator: glossy.cpp was recompiled"; exit 1; }
  [ "$(mtime "$objects/lambert.cpp.o")" != "$before_lambert" ] || { echo "$generator: lambert.cpp was not recompiled"; exit 1; }
  "$dir/build/consumer" > /dev/null
  echo "$generator: touching lambert.brdf rebuilt lambert's outputs and lambert.cpp only"
done
