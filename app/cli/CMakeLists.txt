# Command-line parsing and data-file lookup. No GL, so unit tests can use it.
file(GLOB PS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_cli STATIC ${PS_CLI_SOURCES})
ps_layer(ps_cli cli)
target_link_libraries(ps_cli PUBLIC ps_base CLI11::CLI11)
target_compile_definitions(ps_cli PRIVATE
  PS_VERSION="${PROJECT_VERSION}"
  PS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PS_INSTALL_DATADIR="${CMAKE_INSTALL_PREFIX}/${PS_INSTALL_DATADIR}")
