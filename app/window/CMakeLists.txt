# The window program: the IDE (ui) in a GLFW window on screen, with our own
# GLFW bridge to ImGui (glfw_imgui_platform.h). The only layer besides platform that links GLFW, so that ui
# draws headless too (platform/offscreen_window.h).
add_library(ps_window STATIC window_command.cpp glfw_imgui_platform.cpp glfw_imgui_keys.cpp)
ps_layer(ps_window window)
target_link_libraries(ps_window PUBLIC ps_ui ps_commands ps_platform_glfw)
