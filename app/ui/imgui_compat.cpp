#include "ui/imgui_compat.h"

#include <cstdint>

namespace ps::ui::compat {

namespace {

// GLFW numbers a letter by its capital's ASCII code and F1 as 290, and the
// bridge passes its numbers through as the io.KeysDown index.
constexpr int kLetter(char c) { return int(c); }
constexpr int kFunction(int n) { return 289 + n; }

}  // namespace

int keyIndex(Key key) {
  switch (key) {
    case Key::Left: return ImGui::GetKeyIndex(ImGuiKey_LeftArrow);
    case Key::Right: return ImGui::GetKeyIndex(ImGuiKey_RightArrow);
    case Key::Up: return ImGui::GetKeyIndex(ImGuiKey_UpArrow);
    case Key::Down: return ImGui::GetKeyIndex(ImGuiKey_DownArrow);
    case Key::PageUp: return ImGui::GetKeyIndex(ImGuiKey_PageUp);
    case Key::PageDown: return ImGui::GetKeyIndex(ImGuiKey_PageDown);
    case Key::Home: return ImGui::GetKeyIndex(ImGuiKey_Home);
    case Key::End: return ImGui::GetKeyIndex(ImGuiKey_End);
    case Key::Backspace: return ImGui::GetKeyIndex(ImGuiKey_Backspace);
    case Key::Delete: return ImGui::GetKeyIndex(ImGuiKey_Delete);
    case Key::Enter: return ImGui::GetKeyIndex(ImGuiKey_Enter);
    case Key::KeypadEnter: return ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter);
    case Key::Tab: return ImGui::GetKeyIndex(ImGuiKey_Tab);
    case Key::Escape: return ImGui::GetKeyIndex(ImGuiKey_Escape);
    case Key::A: return ImGui::GetKeyIndex(ImGuiKey_A);
    case Key::C: return ImGui::GetKeyIndex(ImGuiKey_C);
    case Key::V: return ImGui::GetKeyIndex(ImGuiKey_V);
    case Key::X: return ImGui::GetKeyIndex(ImGuiKey_X);
    case Key::Y: return ImGui::GetKeyIndex(ImGuiKey_Y);
    case Key::Z: return ImGui::GetKeyIndex(ImGuiKey_Z);
    case Key::F: return kLetter('F');
    case Key::G: return kLetter('G');
    case Key::O: return kLetter('O');
    case Key::S: return kLetter('S');
    case Key::F3: return kFunction(3);
    case Key::F11: return kFunction(11);
  }
  return -1;
}

bool pressed(Key key, bool repeat) {
  const int index = keyIndex(key);
  return index >= 0 && ImGui::IsKeyPressed(index, repeat);
}

bool ctrlPressed(Key key) {
  const ImGuiIO& io = ImGui::GetIO();
  return io.KeyCtrl && !io.KeyShift && !io.KeyAlt && !io.KeySuper && pressed(key, false);
}

void pushFont(ImFont* font) {
  if (font != nullptr) ImGui::PushFont(font);
}

void popFont(ImFont* font) {
  if (font != nullptr) ImGui::PopFont();
}

ImTextureID textureRef(unsigned glTexture) {
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(glTexture));
}

std::string clipboard() {
  const char* text = ImGui::GetClipboardText();
  return text != nullptr ? text : "";
}

void setClipboard(const std::string& text) { ImGui::SetClipboardText(text.c_str()); }

void wantTextInput() { ImGui::CaptureKeyboardFromApp(true); }

}  // namespace ps::ui::compat
