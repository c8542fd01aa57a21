# Benchmarks that must run where the IDE's libraries are not installed: this
# layer links the core (gl, render, live), the EGL glue and the option
# parser, and no image library, window system or ImGui.
add_library(ps_bench STATIC bench_reload.cpp reload_measure.cpp reload_report.cpp reload_stats.cpp save_styles.cpp
  scratch_dir.cpp)
ps_layer(ps_bench bench)
target_link_libraries(ps_bench PUBLIC ps_cli ps_live ps_platform_egl PRIVATE nlohmann_json::nlohmann_json)

# The travelling binary: GL, EGL, GLEW and the C++ runtime only (README,
# "Reload latency on a GPU").
add_executable(ProgrammableShadingBench bench_main.cpp)
ps_target_warnings(ProgrammableShadingBench)
target_link_libraries(ProgrammableShadingBench PRIVATE ps_bench)
