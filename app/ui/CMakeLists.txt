# The IDE: its frame loop and the ImGui panels, drawn into a platform::Window
# (the GLFW window of app/window, or the offscreen one), so it links no window
# system. UI code calls no gl* function; it asks the render layer to draw.
file(GLOB PS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_ui STATIC ${PS_UI_SOURCES})
ps_layer(ps_ui ui)
target_link_libraries(ps_ui PUBLIC ps_cli ps_live ps_io ps_export ps_platform_egl ps_imgui ps_editor PRIVATE nlohmann_json::nlohmann_json PkgConfig::FONTCONFIG)
