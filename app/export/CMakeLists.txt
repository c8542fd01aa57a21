# Exporting images: stills at any size (tiled, supersampled), frame
# sequences with asynchronous readback, and the metadata that lets a render
# be made again. It draws through render and writes through io; the window
# and the command line both export through here.
file(GLOB PS_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_export STATIC ${PS_EXPORT_SOURCES})
ps_layer(ps_export export)
find_package(Threads REQUIRED)
target_link_libraries(ps_export PUBLIC ps_live ps_io Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
