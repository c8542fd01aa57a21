# Two targets, so that a headless binary links EGL without dragging in GLFW.
add_library(ps_platform_egl STATIC egl_context.cpp offscreen_window.cpp input_queue.cpp)
ps_layer(ps_platform_egl platform)
target_link_libraries(ps_platform_egl PUBLIC ps_gl OpenGL::EGL)

add_library(ps_platform_glfw STATIC glfw_window.cpp glfw_input_event.cpp)
ps_layer(ps_platform_glfw platform)
target_link_libraries(ps_platform_glfw PUBLIC ps_gl glfw)
