#pragma once
// Lines of code on screen, shared by the code editor and the diff view:
// one line drawn in its tokens' colours, and where a column is in x (and
// back), measured with the current font so that any font lines up.
#include <string_view>

#include <imgui.h>

#include "editor/glsl_tokens.h"

namespace ps::ui {

// Draws line at pos (its top left) in the current font.
void drawTokens(ImDrawList* draw, ImVec2 pos, std::string_view line, const editor::LineTokens& lexed);
// The x offset of column (code points) in line.
float columnX(std::string_view line, int column);
// The column nearest to x in line.
int columnAt(std::string_view line, float x);
// Decimal digits of n (at least 1).
int digits(int n);

}  // namespace ps::ui
