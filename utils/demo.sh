#!/usr/bin/env bash
# The main job on the paper's Blinn-Phong: formula in, validated GLSL
# vertex + fragment shaders out, through the brdf-opt | brdf-emit chain.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin
out=build/demo
mkdir -p "$out"
src=examples/paper/blinn-phong-params.brdf
echo "== $src"
cat "$src"
"$bin/brdf-opt" -O2 "$src" | "$bin/brdf-emit" --target=glsl - -o "$out/blinn-phong.frag"
"$bin/brdf-opt" -O2 "$src" | "$bin/brdf-emit" --target=glsl --stage=vertex - -o "$out/blinn-phong.vert"
"$bin/brdf-emit" --target=glsl --emit=reflection -O2 "$src" -o "$out/blinn-phong.json"
glslangValidator -S frag "$out/blinn-phong.frag" > /dev/null
glslangValidator -S vert "$out/blinn-phong.vert" > /dev/null
echo "== $out/blinn-phong.frag (accepted by glslangValidator, as is the .vert)"
cat "$out/blinn-phong.frag"
echo "== wrote $out/blinn-phong.frag $out/blinn-phong.vert $out/blinn-phong.json"
echo "== the showroom scene: every material specialised for GLSL, GLSL ES, HLSL and C++"
"$bin/brdf-emit" --scene=examples/scenes/showroom.json --out-dir="$out/showroom" --report 2>&1 | grep -v "warning\|note\|^ \|\^"
