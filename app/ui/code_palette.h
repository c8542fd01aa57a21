#pragma once
// The code editor's and the diff view's colours on the dark theme: the
// token kinds, the gutter, the cursor and selection, the build's marks.
#include <imgui.h>

#include "editor/glsl_tokens.h"
#include "editor/line_markers.h"

namespace ps::ui::palette {

ImU32 token(editor::TokenKind kind);
ImU32 severity(editor::Severity s, int alpha);

constexpr ImU32 kBackground = IM_COL32(30, 31, 34, 255);
constexpr ImU32 kGutter = IM_COL32(37, 38, 42, 255);
constexpr ImU32 kGutterEdge = IM_COL32(55, 57, 62, 255);
constexpr ImU32 kLineNumber = IM_COL32(110, 114, 122, 255);
constexpr ImU32 kCurrentLineNumber = IM_COL32(210, 212, 216, 255);
constexpr ImU32 kCurrentLine = IM_COL32(255, 255, 255, 14);
constexpr ImU32 kSelection = IM_COL32(38, 79, 140, 200);
constexpr ImU32 kCaret = IM_COL32(235, 235, 235, 255);
constexpr ImU32 kBracket = IM_COL32(200, 200, 120, 200);
constexpr ImU32 kRemoved = IM_COL32(150, 45, 45, 110);
constexpr ImU32 kAdded = IM_COL32(45, 130, 60, 110);
constexpr ImU32 kNoLine = IM_COL32(255, 255, 255, 8);

}  // namespace ps::ui::palette
