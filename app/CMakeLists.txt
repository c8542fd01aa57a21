# One folder, one target, one layer. Dependencies point one way:
#   base <- gl <- render <- shader <- uniforms <- live <- export <- commands <- ui <- window <- main
#   base <- scene <- live (scene files: plain data and their JSON)
#   base <- watch <- shader;  base <- io <- export;  gl <- platform;  base <- cli
#   base <- editor <- ui (the code editor's model: no ImGui, no GL)
# io reads PNG and JPEG itself and loads OpenImageIO from the plugin module
# ps_oiio (app/oiio) only when a file needs another format: nothing links it.
# The core (gl, render, and the live layer: watch, shader, uniforms, live)
# must not see GLFW, ImGui or OpenImageIO, so that a binary built from it
# alone travels to a machine without those libraries; io sees no GL, so the
# image tools need no context. ps_layer (top-level CMakeLists.txt) makes a
# wrong #include fail to compile, and tests/layers checks the rest.
set(PS_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/ProgrammableShading")
add_subdirectory(base)
add_subdirectory(scene)
add_subdirectory(editor)
add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(watch)
add_subdirectory(shader)
add_subdirectory(uniforms)
add_subdirectory(live)
add_subdirectory(io)
add_subdirectory(oiio)
add_subdirectory(export)
add_subdirectory(platform)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(commands)
add_subdirectory(ui)
add_subdirectory(window)
add_subdirectory(ide_bench)

add_executable(ProgrammableShading main.cpp)
ps_target_warnings(ProgrammableShading)
target_link_libraries(ProgrammableShading PRIVATE ps_window ps_commands ps_ide_bench)
install(TARGETS ProgrammableShading RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
