file(GLOB PS_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_gl STATIC ${PS_GL_SOURCES})
ps_layer(ps_gl gl)
target_link_libraries(ps_gl PUBLIC ps_base GLEW::GLEW OpenGL::OpenGL)
