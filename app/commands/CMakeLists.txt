# The program's subcommands, each a function from parsed options to an exit
# status. main.cpp only dispatches to them.
#
# Two targets: probe and normalmap work on the CPU alone, so ps_image_commands
# links the image library and no GL; ps_commands holds the ones that draw.
add_library(ps_image_commands STATIC image_commands.cpp)
ps_layer(ps_image_commands commands)
target_link_libraries(ps_image_commands PUBLIC ps_cli ps_io)

file(GLOB PS_COMMANDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PS_COMMANDS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/image_commands.cpp)
add_library(ps_commands STATIC ${PS_COMMANDS_SOURCES})
ps_layer(ps_commands commands)
target_link_libraries(ps_commands PUBLIC ps_cli ps_live ps_io ps_export ps_platform_egl ps_image_commands
  PRIVATE nlohmann_json::nlohmann_json)
