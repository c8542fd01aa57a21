#!/usr/bin/env bash
# The IDE's overhead (issue 15): the window's whole UI frame (every panel of
# the default layout, the editor holding phong.frag, the Log holding 50
# warnings) against the scene draw inside it, timed by the window itself
# (--frame-log: each frame's wall time, and the scene's full-size draw
# timed to glFinish). The scene animates (displacement.vert reads time), so
# every frame draws it. Runs under its own Xvfb; prints the medians and
# their ratio.
#
#   bench/ide_overhead.sh [PROGRAM] [FRAMES] [QUALITY]
#     defaults: build/app/ProgrammableShading, 100, full (--viewport-quality:
#     full, fast or auto; full is the draw the figures in bench/README.md use)
#
# An animated scene is timed to glFinish once in so many frames
# (live/scene_redraw.h), so the scene median is of fewer values than the
# frame median: run enough frames for several.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
program=${1:-$repo/build/app/ProgrammableShading}
frames=${2:-100}
quality=${3:-full}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Fifty --set values that name no uniform: fifty warnings in the Log.
sets=()
for i in $(seq 1 50); do sets+=(--set "noSuchUniform$i=1"); done
log=$work/frames.txt
cd "$repo"
xvfb-run -a -s "-screen 0 1920x1200x24" bash -c '
  # The shaders first: --set takes every value after it.
  "$0" --window-size 1600x1000 --viewport-quality "$4" --frame-log "$1" shaders/displacement.vert shaders/phong.frag \
    "${@:5}" \
    >"$2/program.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 240); do
    [[ -f $1 ]] && (($(wc -l <"$1") >= $3)) && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.5
  done
  kill $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
' "$program" "$log" "$work" "$frames" "$quality" "${sets[@]}"
if [[ ! -s $log ]]; then
  echo "ide_overhead: the window wrote no frames; its log:" >&2
  cat "$work/program.log" >&2
  exit 1
fi
# Frames after the first ten (start-up, first builds), full size, with a scene draw.
awk -v skip=10 -v q="$quality" '
  function median(a, n,   i, j, t) {
    for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
    return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
  }
  NR > skip && $3 == 1 && $5 == 1 && $6 > 0 { ui[++n] = $2; if ($6 != last) { scene[++m] = $6; last = $6 } }
  END {
    if (n < 5 || m < 2) { print "ide_overhead: too few timed frames (" n " frames, " m " scene timings)"; exit 1 }
    u = median(ui, n); s = median(scene, m)
    printf "ide overhead (viewport " q "): %d UI frames, median %.1f ms; %d scene draws timed, median %.1f ms; ratio %.3f\n", n, u, m, s, u / s
  }' "$log"
