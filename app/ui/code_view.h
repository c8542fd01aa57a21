#pragma once
// Drawing the code editor's child window: the gutter with line numbers and
// mark dots (it stays put when the code scrolls sideways), the current
// line, the selection, the code in colour, the build's marks, the matching
// bracket and the caret. Only the lines in view are drawn.
#include <optional>

#include <imgui.h>

#include "editor/brackets.h"
#include "editor/editor.h"

namespace ps::ui {

// Where things are this frame, in screen coordinates.
struct CodeView {
  ImVec2 window;       // the child window's top left
  ImVec2 size;         // its visible inside, without scrollbars
  ImVec2 origin;       // line 0, column 0, scrolled
  float gutter = 0;    // the gutter's width; the code is drawn right of it
  float lineHeight = 0;
  float charWidth = 0;
  int firstLine = 0, lastLine = 0;  // in view
  int pageLines() const { return lastLine - firstLine > 2 ? lastLine - firstLine - 1 : 1; }
};

// Measures the view; call inside the child window before adding items.
CodeView measureView(const editor::Document& doc);
// The place under a screen position (clamped to the text).
editor::Pos placeAt(const CodeView& view, const editor::Document& doc, ImVec2 at);
// Where the caret's line and column are in content coordinates (no scroll).
ImVec2 caretOffset(const CodeView& view, const editor::Document& doc, editor::Pos p);

struct CodeLook {
  bool caretOn = false;  // focused, in the blink's visible half
  std::optional<editor::BracketPair> brackets;
};

void drawCode(const CodeView& view, editor::Editor& editor, const CodeLook& look);

}  // namespace ps::ui
