# Scene files: several objects, each with its own mesh, transform, shaders,
# textures and uniform values, with a camera, a light and an environment
# (docs/scene-format.md). Plain data and its JSON, no GL: the command line,
# the export record and the window all read a scene through here.
file(GLOB PS_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_scene STATIC ${PS_SCENE_SOURCES})
ps_layer(ps_scene scene)
target_link_libraries(ps_scene PUBLIC ps_base PRIVATE nlohmann_json::nlohmann_json)
