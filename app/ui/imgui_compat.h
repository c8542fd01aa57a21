#pragma once
// The ImGui calls that Dear ImGui 1.86 (Debian's libimgui-dev) spells in a
// way the UI should not repeat: keys, the code font, texture names, the
// clipboard. 1.86 names only the keys its own widgets use (arrows, Enter,
// A, C, V, X, Y, Z, ...), indexed through io.KeyMap; for the rest the UI
// would have to write the window system's numbers, and that is done here,
// once.
#include <string>

#include <imgui.h>

namespace ps::ui::compat {

enum class Key {
  Left, Right, Up, Down, PageUp, PageDown, Home, End, Backspace, Delete, Enter, KeypadEnter, Tab, Escape,
  A, C, F, G, O, S, V, X, Y, Z, F3, F11
};

// The index into io.KeysDown that the window bridge sets for the key
// (window/glfw_imgui_keys.h); tests check it against GLFW's numbers.
int keyIndex(Key key);

// Pressed this frame, or repeating while held (repeat false: only the
// press).
bool pressed(Key key, bool repeat = true);

// Ctrl with the key, and no other modifier, pressed this frame.
bool ctrlPressed(Key key);

// The font at the size the UI uses now (null: the current font).
void pushFont(ImFont* font);
void popFont(ImFont* font);

// An OpenGL texture's name as ImGui::Image takes it (1.86's ImTextureID is
// a pointer; the OpenGL backend reads the name back out of it).
ImTextureID textureRef(unsigned glTexture);

std::string clipboard();
void setClipboard(const std::string& text);

// For a text area that reads keys and characters itself, as InputText
// does: the keyboard is the UI's (io.WantCaptureKeyboard) from the next
// frame on, so the Viewport's r, t and s do not fire while code is typed
// with the pointer over the picture.
void wantTextInput();

}  // namespace ps::ui::compat
