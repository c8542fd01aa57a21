#pragma once
// Where the cursor goes for each movement key, on a document. Words are
// runs of word characters (see utf8.h); Ctrl+Left and Ctrl+Right stop at
// their starts and ends, and step over a line break as one place.
#include "editor/document.h"

namespace ps::editor {

enum class Motion {
  Left, Right, WordLeft, WordRight, Up, Down, PageUp, PageDown, LineStart, LineEnd, DocumentStart, DocumentEnd
};

struct MotionContext {
  int pageLines = 20;     // PageUp and PageDown move by this many lines
  int wantedColumn = -1;  // Up and Down aim at this column when >= 0
};

Pos moved(const Document& doc, Pos from, Motion motion, const MotionContext& context);

// The word around p (or the run of other characters there), for a
// double-click; an empty range on an empty line.
Range wordAt(const Document& doc, Pos p);

// The column of the line's first character that is not a space or a tab.
int indentColumn(const Document& doc, int line);

}  // namespace ps::editor
