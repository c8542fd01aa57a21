# The code editor's model, with no ImGui and no GL: the document and its
# cursor, editing, undo, GLSL highlighting, find and replace, brackets, the
# build's line marks and the line diff. The ImGui view is ui/code_editor;
# keeping the model apart lets the unit tests drive every edit without a
# frame, and lets the view move to another ImGui release without touching it.
file(GLOB PS_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ps_editor STATIC ${PS_EDITOR_SOURCES})
ps_layer(ps_editor editor)
target_link_libraries(ps_editor PUBLIC ps_base)
