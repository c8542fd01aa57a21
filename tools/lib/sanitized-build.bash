# Sourced by tools/sanitizer-check and tools/fuzz-check: one build directory
# for both, so CI compiles the program once for the two. clang, because
# libFuzzer is clang's; AddressSanitizer and UndefinedBehaviorSanitizer on
# everything (PS_FUZZ turns on PS_SANITIZE's flags), libFuzzer's coverage in
# every library (it costs the tests a little speed, not correctness), -O1
# with line tables, the sanitizers' usual setting.
#
#   ps_configure_sanitized REPO BUILD_DIR
ps_configure_sanitized() {
  local repo=$1 build=$2
  command -v clang++ >/dev/null || { echo "clang++ is missing (apt-get install clang)" >&2; return 2; }
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    # Relative paths in the cache's keys, so that a clone elsewhere (CI's)
    # reuses what an earlier clone compiled.
    export CCACHE_BASEDIR=$repo CCACHE_NOHASHDIR=true
  fi
  cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DPS_FUZZ=ON -DPS_BUILD_TESTS=ON \
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" "${launcher[@]}" >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log" >&2; return 2; }
  rm -f "$build.configure.log"
}
