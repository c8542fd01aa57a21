#pragma once
// The code editor's keyboard: ImGui's keys and typed characters this frame
// turned into the editor model's calls. Keys are read before characters:
// the input queue (platform/input_queue.h) ends a frame before a key that
// would change what an earlier event meant, so a frame's keys and
// characters never come out of order.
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
