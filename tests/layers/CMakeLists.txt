# The layer rules as tests (check_layers.cmake says which). They run the
# checker on app/ with the links CMake resolved for each target, and on a
# fixture tree that breaks every rule, which must be caught exactly.
set(PS_LAYER_TARGETS ps_base ps_scene ps_gl ps_render ps_watch ps_shader ps_uniforms ps_live ps_io ps_export
  ps_platform_egl ps_platform_glfw ps_cli ps_bench ps_image_commands ps_commands ps_editor ps_ui ps_window ps_ide_bench ps_oiio)
set(_ps_links "")
foreach(_target IN LISTS PS_LAYER_TARGETS)
  string(APPEND _ps_links "${_target}|$<TARGET_PROPERTY:${_target},LINK_LIBRARIES>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/links.txt CONTENT "${_ps_links}")

add_test(NAME layer_rules COMMAND ${CMAKE_COMMAND}
  -DAPP_DIR=${PROJECT_SOURCE_DIR}/app -DLINKS_FILE=${CMAKE_CURRENT_BINARY_DIR}/links.txt
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME layer_rules_selftest COMMAND ${CMAKE_COMMAND}
  -DAPP_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixture/app -DLINKS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/fixture/links.txt
  -DEXPECT=${CMAKE_CURRENT_SOURCE_DIR}/fixture/expected.txt
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layer_rules layer_rules_selftest PROPERTIES LABELS unit)

# What the binaries load at start (check_needed.cmake); the plugin, which
# must name OpenImageIO, is the control that shows the check can fail.
add_test(NAME startup_needed_libraries COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:ProgrammableShading>
  "-DFORBID=OpenImageIO" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.cmake)
add_test(NAME startup_needed_libraries_bench COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:ProgrammableShadingBench>
  "-DFORBID=OpenImageIO|glfw" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.cmake)
add_test(NAME startup_needed_libraries_control COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:ps_oiio>
  "-DFORBID=OpenImageIO" -DEXPECT_MATCH=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.cmake)
set_tests_properties(startup_needed_libraries startup_needed_libraries_bench startup_needed_libraries_control
  PROPERTIES LABELS unit)
