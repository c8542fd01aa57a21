# The program's subcommands, each a function from parsed options to an exit
# status. main.cpp only dispatches to them.
file(GLOB PS_COMMANDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_commands STATIC ${PS_COMMANDS_SOURCES})
ps_layer(ps_commands commands)
target_link_libraries(ps_commands PUBLIC ps_cli ps_live ps_io ps_export ps_platform_egl PRIVATE nlohmann_json::nlohmann_json)
