# The live layer's shaders: sources and #include expansion, building a
# program from them, the driver's diagnostics, the fallback program.
file(GLOB PS_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_shader STATIC ${PS_SHADER_SOURCES})
ps_layer(ps_shader shader)
target_link_libraries(ps_shader PUBLIC ps_render ps_watch)
