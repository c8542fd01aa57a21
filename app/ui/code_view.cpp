#include "ui/code_view.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ui/code_palette.h"
#include "ui/code_text.h"

namespace ps::ui {

namespace {

// The gap between the gutter and the code, in characters.
constexpr float kCodeMargin = 1.0f;

float lineTop(const CodeView& v, int line) { return v.origin.y + float(line) * v.lineHeight; }
float codeLeft(const CodeView& v) { return v.window.x + v.gutter; }
float textY(const CodeView& v, int line) { return lineTop(v, line) + (v.lineHeight - ImGui::GetFontSize()) * 0.5f; }

void drawSelection(ImDrawList* draw, const CodeView& v, const editor::Document& doc, const editor::Selection& s, int line) {
  if (s.empty() || line < s.start().line || line > s.end().line) return;
  const std::string& text = doc.line(line);
  const float x0 = line == s.start().line ? columnX(text, s.start().column) : 0.0f;
  // The newline of a line the selection goes past shows as a character's width.
  const float x1 = line == s.end().line ? columnX(text, s.end().column) : columnX(text, doc.lineLength(line)) + v.charWidth;
  const float y = lineTop(v, line);
  draw->AddRectFilled(ImVec2(v.origin.x + x0, y), ImVec2(v.origin.x + x1, y + v.lineHeight), palette::kSelection);
}

// The band, the message's first line after the code, and the whole message
// on hover over the line or its dot.
void drawMark(ImDrawList* draw, const CodeView& v, const editor::Document& doc, const editor::Marker& m) {
  const float y = lineTop(v, m.line);
  const ImVec2 lineMin(v.window.x, y), lineMax(v.window.x + v.size.x, y + v.lineHeight);
  draw->AddRectFilled(ImVec2(codeLeft(v), y), lineMax, palette::severity(m.severity, 40));
  const std::string& code = doc.line(m.line);
  const float x = v.origin.x + columnX(code, doc.lineLength(m.line)) + v.charWidth * 3.0f;
  const std::string_view first = std::string_view(m.message).substr(0, m.message.find('\n'));
  draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(x, textY(v, m.line)), palette::severity(m.severity, 230),
                first.data(), first.data() + first.size());
  if (ImGui::IsWindowHovered() && ImGui::IsMouseHoveringRect(lineMin, lineMax)) ImGui::SetTooltip("%s", m.message.c_str());
}

void drawBrackets(ImDrawList* draw, const CodeView& v, const editor::Document& doc, const editor::BracketPair& pair) {
  for (const editor::Pos p : {pair.at, pair.partner}) {
    if (p.line < v.firstLine || p.line > v.lastLine) continue;
    const std::string& text = doc.line(p.line);
    const float x0 = v.origin.x + columnX(text, p.column), x1 = v.origin.x + columnX(text, p.column + 1);
    const float y = lineTop(v, p.line);
    draw->AddRect(ImVec2(x0, y), ImVec2(x1, y + v.lineHeight), palette::kBracket);
  }
}

void drawCaret(ImDrawList* draw, const CodeView& v, const editor::Document& doc, editor::Pos p) {
  const float x = v.origin.x + columnX(doc.line(p.line), p.column);
  const float y = lineTop(v, p.line);
  draw->AddRectFilled(ImVec2(x, y + 1.0f), ImVec2(x + std::max(1.0f, std::round(v.charWidth * 0.15f)), y + v.lineHeight - 1.0f),
                      palette::kCaret);
}

void drawGutter(ImDrawList* draw, const CodeView& v, const editor::Editor& e) {
  const ImVec2 min = v.window, max(v.window.x + v.gutter, v.window.y + v.size.y);
  draw->AddRectFilled(min, max, palette::kGutter);
  draw->AddLine(ImVec2(max.x - 1.0f, min.y), ImVec2(max.x - 1.0f, max.y), palette::kGutterEdge);
  const int caretLine = e.selection().head.line;
  for (int line = v.firstLine; line <= v.lastLine; ++line) {
    const std::string number = std::to_string(line + 1);
    const editor::Marker* m = e.markers().on(line);
    const ImU32 colour = m != nullptr ? palette::severity(m->severity, 255)
                         : line == caretLine ? palette::kCurrentLineNumber : palette::kLineNumber;
    const float right = max.x - v.charWidth * kCodeMargin;
    const float x = right - ImGui::CalcTextSize(number.c_str()).x;
    draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(x, textY(v, line)), colour, number.c_str());
    if (m == nullptr) continue;
    const ImVec2 centre(v.window.x + v.charWidth, lineTop(v, line) + v.lineHeight * 0.5f);
    const float r = v.lineHeight * 0.22f;
    draw->AddCircleFilled(centre, r, palette::severity(m->severity, 255));
    if (ImGui::IsWindowHovered() && ImGui::IsMouseHoveringRect(ImVec2(min.x, centre.y - v.lineHeight * 0.5f),
                                                               ImVec2(max.x, centre.y + v.lineHeight * 0.5f)))
      ImGui::SetTooltip("%s", m->message.c_str());
  }
}

}  // namespace

CodeView measureView(const editor::Document& doc) {
  CodeView v;
  v.window = ImGui::GetWindowPos();
  v.size = ImGui::GetContentRegionAvail();
  v.lineHeight = std::floor(ImGui::GetFontSize() * 1.3f);
  v.charWidth = ImGui::CalcTextSize("0").x;
  // Room for the dot, the digits, and a margin either side.
  v.gutter = std::floor(v.charWidth * (float(digits(doc.lineCount())) + 2.0f + 2.0f * kCodeMargin));
  v.origin = ImVec2(v.window.x + v.gutter + v.charWidth * kCodeMargin - ImGui::GetScrollX(), v.window.y - ImGui::GetScrollY());
  v.firstLine = std::clamp(int(ImGui::GetScrollY() / v.lineHeight), 0, doc.lineCount() - 1);
  v.lastLine = std::clamp(int((ImGui::GetScrollY() + v.size.y) / v.lineHeight), 0, doc.lineCount() - 1);
  return v;
}

editor::Pos placeAt(const CodeView& v, const editor::Document& doc, ImVec2 at) {
  // The row is judged as a float before it becomes an int: with the pointer
  // outside the window ImGui's position is -FLT_MAX, which no int holds.
  const float row = std::floor((at.y - v.origin.y) / v.lineHeight);
  if (!(row >= 0.0f)) return {0, 0};
  if (row >= float(doc.lineCount())) return doc.end();
  const int line = int(row);
  return {line, columnAt(doc.line(line), at.x - v.origin.x)};
}

ImVec2 caretOffset(const CodeView& v, const editor::Document& doc, editor::Pos p) {
  return ImVec2(v.origin.x - v.window.x + ImGui::GetScrollX() + columnX(doc.line(p.line), p.column),
                float(p.line) * v.lineHeight);
}

void drawCode(const CodeView& measured, editor::Editor& e, const CodeLook& look) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const editor::Document& doc = e.document();
  // The view was measured before this frame's keys: an undo or a cut since
  // may have left fewer lines than it counted on.
  CodeView v = measured;
  v.lastLine = std::min(v.lastLine, doc.lineCount() - 1);
  v.firstLine = std::min(v.firstLine, v.lastLine);
  const editor::Selection& sel = e.selection();
  draw->PushClipRect(ImVec2(codeLeft(v), v.window.y), ImVec2(v.window.x + v.size.x, v.window.y + v.size.y), true);
  for (int line = v.firstLine; line <= v.lastLine; ++line) {
    const float y = lineTop(v, line);
    if (line == sel.head.line && sel.empty())
      draw->AddRectFilled(ImVec2(codeLeft(v), y), ImVec2(v.window.x + v.size.x, y + v.lineHeight), palette::kCurrentLine);
    drawSelection(draw, v, doc, sel, line);
    if (const editor::Marker* m = e.markers().on(line)) drawMark(draw, v, doc, *m);
    drawTokens(draw, ImVec2(v.origin.x, textY(v, line)), doc.line(line), e.highlighter().tokens(doc, line));
  }
  if (look.brackets) drawBrackets(draw, v, doc, *look.brackets);
  if (look.caretOn) drawCaret(draw, v, doc, sel.head);
  draw->PopClipRect();
  drawGutter(draw, v, e);
}

}  // namespace ps::ui
