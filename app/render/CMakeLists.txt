# Meshes, camera and scene drawing. Links no window system and no image
# library: images arrive as ps::render::Image, already decoded.

# The teapot's patch data is compiled in, so a binary carries its own teapot.
set(PS_TEAPOT_BPT_FILE ${PROJECT_SOURCE_DIR}/assets/teapot/teapot.bpt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PS_TEAPOT_BPT_FILE})
file(READ ${PS_TEAPOT_BPT_FILE} PS_TEAPOT_BPT_TEXT)
configure_file(teapot_bpt_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/teapot_bpt_text.cpp @ONLY)

file(GLOB PS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_render STATIC ${PS_RENDER_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/teapot_bpt_text.cpp)
ps_layer(ps_render render)
target_link_libraries(ps_render PUBLIC ps_gl glm::glm PRIVATE tinyobjloader::tinyobjloader)
