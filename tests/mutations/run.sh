#!/usr/bin/env bash
# Applies each deliberate bug in tests/mutations/*.patch, one at a time, to a
# scratch copy of the working tree, builds it, runs the suite and reports the
# mutants the suite did not notice. Run it before a release, not in CI.
#
#   tests/mutations/run.sh [--gui] [PATCH...]
#
# Without --gui the suite is the unit and GL tiers; with it, the GUI tier too
# (under xvfb-run). Exit status: 0 when every mutant was caught, 1 otherwise.
#
# What keeps it to a minute or two a mutant on 2 cores:
# - The scratch copy's build hits the compiler cache: the copy is made beside
#   the repository with its build inside, and ccache's base_dir is the folder
#   above, so each object's key is a relative command that is the same from
#   run to run (CCACHE_NOHASHDIR leaves the debug info's folder out of the
#   key; a build of yours with hash_dir = false shares the entries too). The
#   first run compiles everything once; after that only what a patch touches.
# - Only the test binaries are built, not the program and the benchmarks.
# - A patch may name, on its second line, the tests expected to catch it
#   ("Caught by: gl_tests ShaderInputs.*"); those run first, and a failure
#   there is enough. Otherwise, or when they pass, each tier runs with
#   --gtest_fail_fast, unit first: the first failing test ends it.
# A mutant counts as caught only when a test failed; one that survives its
# named tests is judged by the whole suite, so a wrong hint costs time, never
# a verdict.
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

scratch=$(mktemp -d "$(dirname "$repo")/.ps-mutations-XXXXXX") || {
  echo "cannot make a scratch folder beside $repo"; exit 2; }
# Readable by all, as a clone is: a GL test runs the program as nobody.
chmod 755 "$scratch"
tree=$scratch/$(basename "$repo")
# The logs outlive the scratch copy, for a look at what failed.
logs=${TMPDIR:-/tmp}/ps-mutations-logs
rm -rf "$logs"
mkdir -p "$logs"
trap 'cp "$scratch"/*.log "$logs"/ 2>/dev/null; git -C "$repo" worktree remove --force "$tree" >/dev/null 2>&1; rm -rf "$scratch"' EXIT
# The working tree as it is, uncommitted changes included, so a mutant is
# judged against the code being released.
git -C "$repo" worktree add --detach -q "$tree" HEAD
git -C "$repo" diff HEAD >"$scratch/uncommitted.diff"
reset() {
  git -C "$tree" checkout -q -- .
  if [[ -s $scratch/uncommitted.diff ]]; then git -C "$tree" apply "$scratch/uncommitted.diff"; fi
}
reset
build=$tree/build
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$repo")} CCACHE_NOHASHDIR=true
fi
cmake -S "$tree" -B "$build" -G Ninja "${launcher[@]}" >"$scratch/configure.log" 2>&1 || {
  echo "cannot configure the scratch copy; see $scratch/configure.log"; exit 2; }
targets=(tests/unit/unit_tests tests/gl/gl_tests)
((gui)) && targets+=(tests/gui/gui_tests app/ProgrammableShading)

# One binary, with an optional filter; fails when a test failed.
run_tests() {
  local log=$1 binary=$2 filter=${3:-*} limit=600
  case $binary in
    gui_tests)
      timeout 1800 xvfb-run -a -s '-screen 0 1920x1200x24' "$build/tests/gui/gui_tests" --gtest_fail_fast \
        --gtest_filter="$filter" >>"$log" 2>&1 ;;
    *) CI=true timeout $limit "$build/tests/${binary%_tests}/$binary" --gtest_fail_fast --gtest_filter="$filter" \
      >>"$log" 2>&1 ;;
  esac
}

suite() {
  local log=$1
  run_tests "$log" unit_tests || return 1
  run_tests "$log" gl_tests || return 1
  if ((gui)); then run_tests "$log" gui_tests || return 1; fi
  return 0
}

echo "baseline (no mutation)"
ninja -C "$build" "${targets[@]}" >"$scratch/build.log" 2>&1 || { echo "the unmutated copy does not build"; exit 2; }
if ! suite "$scratch/baseline.log"; then
  echo "the suite fails without any mutation (log: $logs/baseline.log):"
  grep '^\[  FAILED  \] [A-Za-z]' "$scratch/baseline.log" | head -5
  tail -5 "$scratch/baseline.log"
  exit 2
fi

survivors=()
for patch in "${patches[@]}"; do
  name=$(basename "$patch" .patch)
  start=$SECONDS
  reset
  if ! git -C "$tree" apply "$patch" 2>"$scratch/$name.apply"; then
    echo "  $name: does not apply any more (update it)"
    survivors+=("$name (stale)")
    continue
  fi
  if ! ninja -C "$build" "${targets[@]}" >"$scratch/$name.build" 2>&1; then
    echo "  $name: does not build (a mutant must compile to test the suite)"
    survivors+=("$name (no build)")
    continue
  fi
  log=$scratch/$name.log  # kept in $logs
  : >"$log"
  caught=0
  hinted="" filter=""
  read -r _ _ hinted filter < <(sed -n '2{/^Caught by: /p}' "$patch")
  if [[ -n ${hinted:-} ]] && ! run_tests "$log" "$hinted" "${filter:-*}"; then caught=1; fi
  if ((!caught)) && ! suite "$log"; then caught=1; fi
  if ((caught)); then
    failed=$(grep -m1 '^\[  FAILED  \] [A-Za-z]' "$log" | sed 's/^\[  FAILED  \] //; s/ (.*//')
    echo "  $name: caught by ${failed:-a test that did not finish (see the log)} ($((SECONDS - start)) s)"
  else
    echo "  $name: SURVIVED: $(head -1 "$patch")"
    survivors+=("$name")
  fi
done
reset

echo
echo "${#patches[@]} mutants, ${#survivors[@]} not caught${survivors:+: ${survivors[*]}}"
((${#survivors[@]} == 0))
