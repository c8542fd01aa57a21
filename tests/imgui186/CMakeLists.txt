# The input bridge's ImGui side built against Debian's Dear ImGui 1.86
# (libimgui-dev), the version the IDE moves to once it no longer needs the
# vendored 1.92's docking and editor: its part of ui/imgui_input.cpp and
# window/glfw_imgui_keys.cpp is compiled and run here, so it works before
# the move rather than after. Nothing else in the build sees this ImGui:
# the sources are compiled into this binary alone, with no ps_ target that
# would bring the vendored headers or library.
pkg_check_modules(DEBIAN_IMGUI REQUIRED IMPORTED_TARGET imgui)
add_executable(imgui186_tests
  ${PROJECT_SOURCE_DIR}/tests/unit/test_imgui_input.cpp
  ${PROJECT_SOURCE_DIR}/app/ui/imgui_input.cpp
  ${PROJECT_SOURCE_DIR}/app/window/glfw_imgui_keys.cpp
  ${PROJECT_SOURCE_DIR}/app/platform/input_queue.cpp
  ${PROJECT_SOURCE_DIR}/app/platform/glfw_input_event.cpp)
ps_target_warnings(imgui186_tests)
# The layers' include roots (top-level ps_layer) for the three folders.
target_include_directories(imgui186_tests PRIVATE "${PROJECT_BINARY_DIR}/layers/ps_platform_egl"
  "${PROJECT_BINARY_DIR}/layers/ps_ui" "${PROJECT_BINARY_DIR}/layers/ps_window")
target_link_libraries(imgui186_tests PRIVATE PkgConfig::DEBIAN_IMGUI glfw GTest::gtest_main)
add_test(NAME imgui186_tests COMMAND imgui186_tests)
set_tests_properties(imgui186_tests PROPERTIES LABELS unit TIMEOUT 60)
