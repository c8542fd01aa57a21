# bench frames' IDE figure: the whole IDE (ui) drawn offscreen on EGL
# against the scene alone. A layer of its own so that bench stays free of
# ImGui while both binaries that run bench frames carry the IDE: the
# travelling one links this and no GLFW or OpenImageIO (tests/layers).
add_library(ps_ide_bench STATIC ide_frames.cpp)
ps_layer(ps_ide_bench ide_bench)
target_link_libraries(ps_ide_bench PUBLIC ps_bench ps_ui ps_commands ps_platform_egl)

# The travelling binary (README, "Reload latency on a GPU"): `bench reload`
# and `bench frames` with GL, EGL, GLEW, tinyobjloader, ImGui compiled in,
# libpng and libjpeg (the IDE's screenshot and export code) and the C++
# runtime; no GLFW, no OpenImageIO.
add_executable(ProgrammableShadingBench bench_main.cpp)
ps_target_warnings(ProgrammableShadingBench)
target_link_libraries(ProgrammableShadingBench PRIVATE ps_ide_bench)
set_target_properties(ProgrammableShadingBench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/app/bench")
