#!/usr/bin/env bash
# Renders every figure of docs/ and of the README's gallery into OUTDIR,
# through `ProgrammableShading render` (found on PATH, else in build/app/).
# The images committed in docs/images/ are this script's output; the GL test
# tests/gl/test_figures.cpp runs it and compares each one with its committed
# copy (within 2/255 on llvmpipe).
#
#   docs/figures.sh OUTDIR
set -euo pipefail

if (($# != 1)); then
  echo "usage: docs/figures.sh OUTDIR" >&2
  exit 2
fi
out=$1
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
program=$(command -v ProgrammableShading || true)
[[ -n $program ]] || program=$repo/build/app/ProgrammableShading
if [[ ! -x $program ]]; then
  echo "figures.sh: cannot find ProgrammableShading on PATH or in $repo/build/app" >&2
  exit 2
fi
mkdir -p "$out"
cd "$repo"

size=480x360
flat=docs/images/flat_normals.png
probe=images/lightprobe.jpg
render() { "$program" render --quiet --size "$size" "$@"; }

# Question 1: per-vertex against per-fragment lighting on a plane of 4x4 quads.
render docs/shaders/gouraud.vert docs/shaders/gouraud.frag "$probe" "$flat" --plane-quads 4 \
  --set shininess=48 --out "$out/interpolation_vertex.png"
render shaders/default.vert shaders/phong.frag "$probe" "$flat" --plane-quads 4 \
  --set shininess=48 --out "$out/interpolation_fragment.png"

# Question 2: the same waves displaced, and as a normal map on the flat plane.
"$program" render --quiet --size 512x512 docs/shaders/wave_normals.frag --set heightAmplitude=0.08 \
  --out "$out/wave_normals.png"
render shaders/displacement.vert shaders/phong.frag "$probe" "$flat" --set heightAmplitude=0.08 \
  --out "$out/waves_displaced.png"
render shaders/default.vert shaders/phong.frag "$probe" "$out/wave_normals.png" \
  --out "$out/waves_normal_mapped.png"

# Question 4: environment mapping on the teapot.
render shaders/default.vert shaders/lightprobe.frag "$probe" "$flat" --mesh teapot --out "$out/probe_teapot.png"

# The gallery: the four seed combinations, water, the teapot displaced, a
# fragment shader alone, the boat floating on the water.
render shaders/default.vert shaders/phong.frag --out "$out/seed_default_phong.png"
render shaders/default.vert shaders/lightprobe.frag --out "$out/seed_default_lightprobe.png"
render shaders/displacement.vert shaders/phong.frag --out "$out/seed_displacement_phong.png"
render shaders/displacement.vert shaders/lightprobe.frag --out "$out/seed_displacement_lightprobe.png"
render shaders/water.vert shaders/water.frag --time 2 --set heightAmplitude=0.08 --set heightFrequency=3 \
  --out "$out/water.png"
render shaders/displacement.vert shaders/phong.frag --mesh teapot --set heightAmplitude=0.06 \
  --out "$out/teapot_displaced.png"
render shaders/examples/plasma.frag --time 1 --out "$out/plasma.png"
render --scene scenes/boat.json --time 1.3 --out "$out/boat.png"
