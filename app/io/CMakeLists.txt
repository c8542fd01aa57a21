# Image files, and the tools that make the shipped images. No GL: images
# arrive and leave as ps::Image (base/image.h). PNG and JPEG are decoded here
# by libpng and libjpeg-turbo; every other format goes to the OpenImageIO
# plugin (app/oiio), which oiio_plugin.cpp loads only when a file needs it.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
file(GLOB PS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_io STATIC ${PS_IO_SOURCES})
ps_layer(ps_io io)
target_link_libraries(ps_io PUBLIC ps_base PRIVATE PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS})
# Where the loader looks for the plugin besides next to the executable: the
# install's plugin folder relative to its bin/, and this build's copy.
file(RELATIVE_PATH _ps_plugin_rel "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
  "${CMAKE_INSTALL_PREFIX}/${PS_PLUGIN_INSTALL_DIR}")
set_source_files_properties(oiio_plugin.cpp PROPERTIES COMPILE_DEFINITIONS
  "PS_OIIO_BUILD_PATH=\"$<TARGET_FILE:ps_oiio>\";PS_PLUGIN_INSTALL_RELATIVE=\"${_ps_plugin_rel}\"")
# Whatever reads images through io gets the plugin built with it.
add_dependencies(ps_io ps_oiio)
