# Benchmarks that must run where the IDE's libraries are not installed: this
# layer links the core (gl, render, live), the EGL glue and the option
# parser, and no image library, window system or ImGui.
add_library(ps_bench STATIC bench_reload.cpp reload_measure.cpp reload_report.cpp reload_stats.cpp save_styles.cpp
  scratch_dir.cpp bench_startup.cpp process_timing.cpp plain_texture.cpp bench_frames.cpp frames_floor.cpp
  frames_measure.cpp frames_report.cpp frames_scenes.cpp frames_session.cpp frame_timer.cpp uniform_snapshot.cpp
  compile_measure.cpp)
ps_layer(ps_bench bench)
target_link_libraries(ps_bench PUBLIC ps_cli ps_live ps_platform_egl PRIVATE nlohmann_json::nlohmann_json)


# The floor `bench startup` compares `render` with (startup_floor.cpp): raw
# EGL, GL and libpng in one plain process, none of the program's layers.
find_package(PNG REQUIRED)
add_executable(ps_startup_floor startup_floor.cpp)
ps_target_warnings(ps_startup_floor)
target_link_libraries(ps_startup_floor PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG)
add_executable(ps_window_floor startup_floor.cpp)
ps_target_warnings(ps_window_floor)
target_compile_definitions(ps_window_floor PRIVATE PS_FLOOR_WINDOW)
target_link_libraries(ps_window_floor PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG glfw)
# bench startup runs them, so they come with the program.
add_dependencies(ps_bench ps_startup_floor ps_window_floor)
