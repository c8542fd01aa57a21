# The live session: ties the watcher, the shader builds and the uniforms to
# one scene (its meshes, textures and clock). No GLFW, ImGui or OIIO.
file(GLOB PS_LIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_live STATIC ${PS_LIVE_SOURCES})
ps_layer(ps_live live)
target_link_libraries(ps_live PUBLIC ps_watch ps_shader ps_uniforms ps_render ps_scene PRIVATE nlohmann_json::nlohmann_json)
