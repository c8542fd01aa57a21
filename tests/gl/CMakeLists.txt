# Tier two: tests that need an OpenGL context, made headlessly through EGL
# (Mesa's llvmpipe on a machine without a GPU). Without a context they skip,
# except under CI=true, where they fail (gl_fixture.h).
file(GLOB PS_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gl_tests ${PS_GL_TESTS})
ps_target_warnings(gl_tests)
target_compile_definitions(gl_tests PRIVATE ${PS_TEST_DEFINITIONS}
  PS_APP_BINARY="$<TARGET_FILE:ProgrammableShading>" PS_BENCH_BINARY="$<TARGET_FILE:ProgrammableShadingBench>")
# ps_io writes the images the render-command tests feed the real binary.
# ps_ui for the File menu's and the drop handler's work (test_file_commands.cpp), which needs a scene.
# nlohmann_json reads bench startup's report (test_bench_startup.cpp).
target_link_libraries(gl_tests PRIVATE ps_live ps_render ps_platform_egl ps_io ps_export ps_ui
  nlohmann_json::nlohmann_json GTest::gtest_main)
# The command tests run the program itself, so it must be built first.
add_dependencies(gl_tests ProgrammableShading ProgrammableShadingBench)
# One process for the whole binary: every process makes an EGL context,
# which costs far more than most tests themselves.
add_test(NAME gl_tests COMMAND gl_tests --gtest_filter=-Soak.*:BenchFrames.*:BenchReload.*)
set_tests_properties(gl_tests PROPERTIES LABELS gl TIMEOUT 600)
# The soak (test_soak.cpp) is minutes of reloads on its own, so it is a test
# of its own that ctest -j runs beside the others.
add_test(NAME gl_soak COMMAND gl_tests --gtest_filter=Soak.*)
set_tests_properties(gl_soak PROPERTIES LABELS "gl;soak" TIMEOUT 900)
# `bench frames --quick` at 64x36 in both binaries (test_bench_frames.cpp):
# its own entry, so that a benchmark that rots fails by name.
add_test(NAME bench_frames COMMAND gl_tests --gtest_filter=BenchFrames.*)
set_tests_properties(bench_frames PROPERTIES LABELS "gl;bench" TIMEOUT 120)
# `bench reload --saves 2` in both binaries (test_bench_reload.cpp), the same way.
add_test(NAME bench_reload COMMAND gl_tests --gtest_filter=BenchReload.*)
set_tests_properties(bench_reload PROPERTIES LABELS "gl;bench" TIMEOUT 180)
