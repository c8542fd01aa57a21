# The live layer's uniforms: reflection of a linked program, the annotations
# in its source, the table of values that survives recompiles, presets.
file(GLOB PS_UNIFORMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_uniforms STATIC ${PS_UNIFORMS_SOURCES})
ps_layer(ps_uniforms uniforms)
target_link_libraries(ps_uniforms PUBLIC ps_shader PRIVATE nlohmann_json::nlohmann_json)
