# Image files through OpenImageIO, and the tools that make the shipped images.
# No GL: images arrive and leave as ps::Image (base/image.h).
file(GLOB PS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_io STATIC ${PS_IO_SOURCES})
ps_layer(ps_io io)
target_link_libraries(ps_io PUBLIC ps_base OpenImageIO::OpenImageIO)
