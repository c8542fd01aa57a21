# One folder, one layer. Dependencies point one way:
#   gl <- render <- live <- export <- commands <- ui <- main;  io and platform
#   sit beside them (export writes through io).
# gl, render and live must not see GLFW, ImGui or OpenImageIO, so that a binary
# built from them alone can travel to a machine without those libraries.
add_subdirectory(base)
add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(live)
add_subdirectory(io)
add_subdirectory(export)
add_subdirectory(platform)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(commands)
add_subdirectory(ui)

add_executable(ProgrammableShading main.cpp)
ps_target_warnings(ProgrammableShading)
target_link_libraries(ProgrammableShading PRIVATE ps_ui ps_commands ps_bench)
install(TARGETS ProgrammableShading RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
