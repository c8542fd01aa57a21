# Tier three: the real window under a virtual X server, driven by synthetic
# input (xdotool's XTEST events), exactly as a user's keys and mouse arrive.
add_executable(gui_tests test_viewer_window.cpp test_hostile_window.cpp test_ide_reload.cpp test_ide_idle.cpp test_uniforms_panel.cpp test_export_panel.cpp
  test_editor_typing.cpp test_editor_disk.cpp test_scene_redraw.cpp test_fits_window.cpp test_mesh_window.cpp
  test_texture_slot.cpp test_texture_streaming.cpp test_startup_frames.cpp test_hostile_files_window.cpp
  test_gui_session.cpp test_scene_window.cpp test_course_window.cpp test_probe_button.cpp test_viewport_quality.cpp
  test_panel_layout_window.cpp
  gui_session.cpp)
ps_target_warnings(gui_tests)
target_compile_definitions(gui_tests PRIVATE ${PS_TEST_DEFINITIONS}
  PS_BINARY="$<TARGET_FILE:ProgrammableShading>")
# ps_export for the scene record the Export tab's files carry.
# ps_ui for export_layout.h and panel_layout.h, where the Export tab's rows
# and the panels are, so a click lands on the control the panel draws there.
# nlohmann_json reads the layout report (test_fits_window.cpp).
target_link_libraries(gui_tests PRIVATE ps_io ps_export ps_ui nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(gui_tests ProgrammableShading)

# The tests get their own X server from xvfb-run, so they never touch a real
# display; its screen fits the typing test's 1600x1000 window. Without
# xvfb-run they look for $DISPLAY and skip (fail under CI). -noreset: an X
# server resets when its last client leaves, which is between every two
# tests here, and a window opened during the reset fails with "Failed to
# open display" (EditorDisk.CleanFocusedBufferFollowsTheDisk failed so, twice).
find_program(PS_XVFB_RUN xvfb-run)
if(PS_XVFB_RUN)
  add_test(NAME gui_tests COMMAND ${PS_XVFB_RUN} -a -s "-screen 0 1920x1200x24 -noreset" $<TARGET_FILE:gui_tests>)
else()
  add_test(NAME gui_tests COMMAND gui_tests)
endif()
# Serial: the tests time what the user would see (a reload within a second,
# an idle window using no CPU), which other tests' load would distort. The
# whole tier takes about 360 s on a 2-core machine that is building too.
set_tests_properties(gui_tests PROPERTIES LABELS gui TIMEOUT 600 RUN_SERIAL TRUE)
