#pragma once
// The ImGui calls of the code editor and its diff view that differ between
// Dear ImGui 1.92 (vendored in third_party/imgui) and 1.86 (Debian's, which
// the project moves to next): keys, fonts, child windows, the clipboard and
// the input queue's ordering. Everything else those views call exists in
// both, so moving to 1.86 rewrites imgui_compat.cpp and nothing else.
#include <string>

#include <imgui.h>

namespace ps::ui::compat {

enum class Key {
  Left, Right, Up, Down, PageUp, PageDown, Home, End, Backspace, Delete, Enter, KeypadEnter, Tab, Escape,
  A, C, F, V, X, Y, Z, F3
};

// Pressed this frame, or repeating while held.
bool pressed(Key key);

// The font at the size the UI uses now (null: the current font).
void pushFont(ImFont* font);
void popFont(ImFont* font);

// A child window with or without a border.
bool beginChild(const char* id, ImVec2 size, bool border, ImGuiWindowFlags flags);

std::string clipboard();
void setClipboard(const std::string& text);

// For a text area that reads keys and characters itself: asks ImGui to hand
// them over in the order they were typed (1.92 keeps a key and a character
// that came in the same frame apart only while text input is wanted).
void wantTextInput();

}  // namespace ps::ui::compat
