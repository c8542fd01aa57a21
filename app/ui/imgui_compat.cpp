// Dear ImGui 1.92's side of the calls that differ (see imgui_compat.h).
// For 1.86: pressed() becomes ImGui::IsKeyPressed(ImGui::GetKeyIndex(k))
// for the keys ImGuiKey_ names there, and the backend's key code (GLFW_KEY_F
// is 'F', GLFW_KEY_F3 is 292) for F and F3; pushFont(font) is
// ImGui::PushFont(font); beginChild passes `border` as the bool it takes;
// wantTextInput() has nothing to do (1.86 has no event queue: keys and
// characters of one frame arrive together and are read in that order).
#include "ui/imgui_compat.h"

#include <imgui_internal.h>

namespace ps::ui::compat {

namespace {

ImGuiKey imguiKey(Key key) {
  switch (key) {
    case Key::Left: return ImGuiKey_LeftArrow;
    case Key::Right: return ImGuiKey_RightArrow;
    case Key::Up: return ImGuiKey_UpArrow;
    case Key::Down: return ImGuiKey_DownArrow;
    case Key::PageUp: return ImGuiKey_PageUp;
    case Key::PageDown: return ImGuiKey_PageDown;
    case Key::Home: return ImGuiKey_Home;
    case Key::End: return ImGuiKey_End;
    case Key::Backspace: return ImGuiKey_Backspace;
    case Key::Delete: return ImGuiKey_Delete;
    case Key::Enter: return ImGuiKey_Enter;
    case Key::KeypadEnter: return ImGuiKey_KeypadEnter;
    case Key::Tab: return ImGuiKey_Tab;
    case Key::Escape: return ImGuiKey_Escape;
    case Key::A: return ImGuiKey_A;
    case Key::C: return ImGuiKey_C;
    case Key::F: return ImGuiKey_F;
    case Key::V: return ImGuiKey_V;
    case Key::X: return ImGuiKey_X;
    case Key::Y: return ImGuiKey_Y;
    case Key::Z: return ImGuiKey_Z;
    case Key::F3: return ImGuiKey_F3;
  }
  return ImGuiKey_None;
}

}  // namespace

bool pressed(Key key) { return ImGui::IsKeyPressed(imguiKey(key), true); }

// 0: the size stays the UI's, so the code scales with it.
void pushFont(ImFont* font) {
  if (font != nullptr) ImGui::PushFont(font, 0.0f);
}

void popFont(ImFont* font) {
  if (font != nullptr) ImGui::PopFont();
}

bool beginChild(const char* id, ImVec2 size, bool border, ImGuiWindowFlags flags) {
  return ImGui::BeginChild(id, size, border ? ImGuiChildFlags_Borders : ImGuiChildFlags_None, flags);
}

std::string clipboard() {
  const char* text = ImGui::GetClipboardText();
  return text != nullptr ? text : "";
}

void setClipboard(const std::string& text) { ImGui::SetClipboardText(text.c_str()); }

void wantTextInput() { ImGui::GetCurrentContext()->PlatformImeData.WantTextInput = true; }

}  // namespace ps::ui::compat
