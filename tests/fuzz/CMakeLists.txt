# libFuzzer targets (PS_FUZZ=ON, clang): one per parser of outside input.
# Each target is a fuzzer binary; `ninja fuzzers` builds them all, and
# tools/fuzz-check runs each for a bounded time from its seeds in
# tests/fuzz/seeds/<name>/ and replays every past crash in
# tests/fuzz/regressions/<name>/.
set(PS_FUZZ_TARGETS
  "diagnostics:ps_shader"
  "annotations:ps_uniforms"
  "includes:ps_shader"
  "preset:ps_uniforms"
  "record:ps_export"
  "scene:ps_scene"
  "bpt:ps_render"
  "obj:ps_render"
  "text:ps_watch")
add_custom_target(fuzzers)
foreach(entry IN LISTS PS_FUZZ_TARGETS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  ps_target_warnings(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
endforeach()
