#!/usr/bin/env bash
# Applies each deliberate bug in tests/mutations/*.patch, one at a time, to a
# scratch copy of the working tree, builds it, runs the suite and reports the
# mutants the suite did not notice. Run it before a release (it builds once per
# patch: with ccache, about a minute each on 2 cores), not in CI.
#
#   tests/mutations/run.sh [--gui] [PATCH...]
#
# Without --gui the suite is the unit and GL tiers; with it, the GUI tier too
# (under xvfb-run). Exit status: 0 when every mutant was caught, 1 otherwise.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
gui=0
patches=()
for arg in "$@"; do
  case $arg in
    --gui) gui=1 ;;
    *) patches+=("$(realpath "$arg")") ;;
  esac
done
((${#patches[@]})) || patches=("$here"/*.patch)

scratch=$(mktemp -d "${TMPDIR:-/tmp}/ps-mutations-XXXXXX")
trap 'git -C "$repo" worktree remove --force "$scratch/tree" >/dev/null 2>&1; rm -rf "$scratch"' EXIT
# The working tree as it is, uncommitted changes included, so a mutant is
# judged against the code being released.
git -C "$repo" worktree add --detach -q "$scratch/tree" HEAD
git -C "$repo" diff HEAD >"$scratch/uncommitted.diff"
tree=$scratch/tree
reset() {
  git -C "$tree" checkout -q -- .
  if [[ -s $scratch/uncommitted.diff ]]; then git -C "$tree" apply "$scratch/uncommitted.diff"; fi
}
reset
build=$scratch/build
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$tree" -B "$build" -G Ninja "${launcher[@]}" >"$scratch/configure.log" 2>&1 || {
  echo "cannot configure the scratch copy; see $scratch/configure.log"; exit 2; }

suite() {
  local log=$1
  timeout 300 "$build/tests/unit/unit_tests" >"$log" 2>&1 || return 1
  CI=true timeout 600 "$build/tests/gl/gl_tests" >>"$log" 2>&1 || return 1
  if ((gui)); then
    timeout 1800 xvfb-run -a -s '-screen 0 1920x1200x24' "$build/tests/gui/gui_tests" >>"$log" 2>&1 || return 1
  fi
  return 0
}

echo "baseline (no mutation)"
ninja -C "$build" >"$scratch/build.log" 2>&1 || { echo "the unmutated copy does not build"; exit 2; }
suite "$scratch/baseline.log" || { echo "the suite fails without any mutation; see $scratch/baseline.log"; exit 2; }

survivors=()
for patch in "${patches[@]}"; do
  name=$(basename "$patch" .patch)
  reset
  if ! git -C "$tree" apply "$patch" 2>"$scratch/$name.apply"; then
    echo "  $name: does not apply any more (update it)"
    survivors+=("$name (stale)")
    continue
  fi
  if ! ninja -C "$build" >"$scratch/$name.build" 2>&1; then
    echo "  $name: does not build (a mutant must compile to test the suite)"
    survivors+=("$name (no build)")
  elif suite "$scratch/$name.log"; then
    echo "  $name: SURVIVED: $(head -1 "$patch")"
    survivors+=("$name")
  else
    failed=$(grep -c '^\[  FAILED  \] [A-Za-z]' "$scratch/$name.log")
    echo "  $name: caught ($((failed / 2)) failing tests)"
  fi
done
reset

echo
echo "${#patches[@]} mutants, ${#survivors[@]} not caught${survivors:+: ${survivors[*]}}"
((${#survivors[@]} == 0))
