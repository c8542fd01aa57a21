# The OpenImageIO plugin: a module the program dlopen()s the first time a
# file needs a format the small codecs in io/ do not handle (EXR, TIFF, HDR,
# CMYK JPEG, any other). Nothing links it, so OpenImageIO and the ~260
# libraries Debian's build of it pulls in are not loaded at start (issue 14).
# It shares only io's headers with the program (io/oiio_abi.h), not its code.
add_library(ps_oiio MODULE oiio_backend.cpp)
ps_layer(ps_oiio oiio)
target_include_directories(ps_oiio PRIVATE "${PROJECT_BINARY_DIR}/layers/ps_io" "${PROJECT_BINARY_DIR}/layers/ps_base")
target_link_libraries(ps_oiio PRIVATE OpenImageIO::OpenImageIO)
# ps_oiio.so beside build/app/ProgrammableShading, where the loader looks first.
set_target_properties(ps_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/app"
  CXX_VISIBILITY_PRESET hidden)
install(TARGETS ps_oiio LIBRARY DESTINATION ${PS_PLUGIN_INSTALL_DIR})
