#include "ui/code_text.h"

#include "editor/utf8.h"
#include "ui/code_palette.h"

namespace ps::ui {

void drawTokens(ImDrawList* draw, ImVec2 pos, std::string_view line, const editor::LineTokens& lexed) {
  ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize();
  float x = pos.x;
  for (const editor::Token& t : lexed.tokens) {
    const char* begin = line.data() + t.begin;
    const char* end = line.data() + t.end;
    draw->AddText(font, size, ImVec2(x, pos.y), palette::token(t.kind), begin, end);
    x += ImGui::CalcTextSize(begin, end).x;
  }
}

float columnX(std::string_view line, int column) {
  const std::size_t bytes = editor::byteOf(line, column);
  return ImGui::CalcTextSize(line.data(), line.data() + bytes).x;
}

int columnAt(std::string_view line, float x) {
  float left = 0.0f;
  const int n = editor::codePoints(line);
  for (int c = 0; c < n; ++c) {
    const std::size_t from = editor::byteOf(line, c), to = editor::byteOf(line, c + 1);
    const float width = ImGui::CalcTextSize(line.data() + from, line.data() + to).x;
    if (x < left + width * 0.5f) return c;
    left += width;
  }
  return n;
}

int digits(int n) {
  int d = 1;
  for (; n >= 10; n /= 10) ++d;
  return d;
}

}  // namespace ps::ui
