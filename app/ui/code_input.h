#pragma once
// The code editor's keyboard: ImGui's keys and typed characters this frame
// turned into the editor model's calls. Keys are read before characters:
// with the input queue kept in order (compat::wantTextInput), a frame holds
// either keys that are no text or characters, never both out of order.
#include "editor/editor.h"

namespace ps::ui {

struct KeyResult {
  bool moved = false;        // the cursor moved or the text changed: keep it in view
  bool openFind = false;     // Ctrl+F
  bool findNext = false;     // F3
  bool findPrevious = false; // Shift+F3
};

KeyResult handleKeys(editor::Editor& editor, int pageLines);

}  // namespace ps::ui
