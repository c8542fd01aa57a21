# Tier one: no GL context, no display. Parsers, meshes, camera, CLI, maths.
file(GLOB PS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(unit_tests ${PS_UNIT_TESTS})
ps_target_warnings(unit_tests)
target_compile_definitions(unit_tests PRIVATE ${PS_TEST_DEFINITIONS})
# OpenImageIO directly: the small codecs' tests compare with its reading of
# the same files (test_small_codecs.cpp); the program itself links none.
target_link_libraries(unit_tests PRIVATE ps_cli ps_live ps_render ps_io ps_export ps_ui ps_window OpenImageIO::OpenImageIO
  GTest::gtest_main)
# One process for the whole binary: starting one per test (this binary
# links OpenImageIO, see above) cost more than the tests.
add_test(NAME unit_tests COMMAND unit_tests)
set_tests_properties(unit_tests PROPERTIES LABELS unit TIMEOUT 600)
