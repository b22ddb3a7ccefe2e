#!/bin/sh
# Installs the built tree into a temporary prefix, then builds this folder's
# consumer project against it with Ninja and with Make; the tools must run
# from the prefix alone, and touching one .brdf must rebuild only what
# depends on it.
#   package-test.sh BUILD_DIR SOURCE_DIR WORK_DIR [PYTHON]
# PYTHON is the interpreter the module was configured for.
set -eu
build=$1 source=$2 work=$3 python=${4:-python3}
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
# The prefix is the user base of the configured interpreter, as with the
# README's --prefix "$HOME/.local": the module must land in its user site.
PYTHONUSERBASE="$prefix" cmake --install "$build" --prefix "$prefix" > "$work/install.log"
# Installed files are stripped by default (docs/cmake.md).
if readelf -S "$prefix/bin/brdf-emit" | grep -q '[.]symtab'; then
  echo "brdf-emit is installed with its symbols: stripping is the default"
  exit 1
fi

# Only the public API's headers are installed (docs/api.md): include/brdfc/
# and nothing of the compiler's own include/brdf/.
if [ -e "$prefix/include/brdf" ] || find "$prefix/include" -name '*.h' ! -path "$prefix/include/brdfc/*" | grep -q .; then
  echo "the install holds headers outside include/brdfc/:"
  find "$prefix/include" -name '*.h' ! -path "$prefix/include/brdfc/*"
  exit 1
fi

# The tools from the prefix, with nothing of the build tree on the path.
env -i PATH=/usr/bin:/bin "$prefix/bin/brdf-emit" --target=cpp -O2 "$prefix/share/brdfc/examples/ggx.brdf" > "$work/ggx.h"
grep -q "namespace brdf" "$work/ggx.h"
env -i PATH=/usr/bin:/bin "$prefix/bin/brdf-opt" --version
# Nothing installed loads anything from the build tree.
build_abs=$(cd "$build" && pwd)
if ldd "$prefix"/bin/* "$prefix"/lib*/libbrdfc.so* "$(find "$prefix" -name 'brdfc.cpython*')" 2>/dev/null | grep -F "=> $build_abs"; then
  echo "an installed file still loads from $build_abs"
  exit 1
fi

# The installed Python module, when it was built.
module=$(find "$prefix" -name 'brdfc.cpython*' | head -n 1)
if [ -n "$module" ]; then
  # The configured interpreter finds it with no PYTHONPATH (docs/python.md).
  interpreter=$("$python" -c 'import sys; print(sys.executable)')
  env -i PATH=/usr/bin:/bin PYTHONUSERBASE="$prefix" "$interpreter" -c \
    "import brdfc; c = brdfc.Compiler(); m = c.compile_file('$prefix/share/brdfc/examples/ggx.brdf'); print('python:', m.name, sorted(c.emit_all(m, 'glsl')))"
fi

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
  cmake -S "$dir/src" -B "$dir/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" > "$dir/configure.log" 2>&1 ||
    { cat "$dir/configure.log"; exit 1; }
  cmake --build "$dir/build" > "$dir/build.log" 2>&1 || { cat "$dir/build.log"; exit 1; }
  "$dir/build/consumer"
  shaders=$dir/build/brdf-shaders objects=$dir/build/CMakeFiles/consumer.dir
  before_header=$(mtime "$shaders/glossy.h") before_frag=$(mtime "$shaders/glossy.frag")
  before_object=$(mtime "$objects/glossy.cpp.o") before_lambert=$(mtime "$objects/lambert.cpp.o")
  sleep 1
  touch "$dir/src/lambert.brdf"
  cmake --build "$dir/build" > "$dir/rebuild.log" 2>&1 || { cat "$dir/rebuild.log"; exit 1; }
  [ "$(mtime "$shaders/glossy.h")" = "$before_header" ] || { echo "$generator: glossy.h was regenerated"; exit 1; }
  [ "$(mtime "$shaders/glossy.frag")" = "$before_frag" ] || { echo "$generator: glossy.frag was regenerated"; exit 1; }
  [ "$(mtime "$objects/glossy.cpp.o")" = "$before_object" ] || { echo "$generator: glossy.cpp was recompiled"; exit 1; }
  [ "$(mtime "$objects/lambert.cpp.o")" != "$before_lambert" ] || { echo "$generator: lambert.cpp was not recompiled"; exit 1; }
  "$dir/build/consumer" > /dev/null
  echo "$generator: touching lambert.brdf rebuilt lambert's outputs and lambert.cpp only"
done
