#include "ui/code_editor.h"

#include <TextEditor.h>

#include <algorithm>
#include <string_view>

namespace ps::ui {

struct CodeEditor::State {
  TextEditor editor;
  std::uint64_t revision = 0;
  bool followed = false;
  bool changed = false;  // set by the widget's transaction callback
  std::vector<LineMarker> markers;
  // What each marked line's user data points at: the widget moves a line's
  // user data with the line, so a mark stays on its code as lines are added
  // or removed above it until the next build says otherwise.
  std::vector<std::unique_ptr<LineMarker>> lineData;

  void applyMarkers();
  void replaceChangedLines(const std::string& now, const std::string& wanted);
};

namespace {

constexpr std::size_t kDecorationGlyphs = 2;

ImU32 severityColour(live::Severity s, int alpha) {
  switch (s) {
    case live::Severity::Error: return IM_COL32(235, 80, 80, alpha);
    case live::Severity::Warning: return IM_COL32(230, 185, 60, alpha);
    case live::Severity::Note: return IM_COL32(150, 150, 160, alpha);
  }
  return IM_COL32(255, 255, 255, alpha);
}

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      lines.push_back(text.substr(start));
      return lines;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
}

// The widget counts glyphs (code points), not bytes, within a line.
std::size_t glyphCount(std::string_view line) {
  return std::size_t(std::count_if(line.begin(), line.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string joinLines(const std::vector<std::string_view>& lines, std::size_t from, std::size_t to, bool newlineAfterEach) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) {
    out += lines[i];
    if (newlineAfterEach || i + 1 < to) out += '\n';
  }
  return out;
}

}  // namespace

// The part that differs, found by whole lines from either end, goes in as
// one replacement: the lines around it keep their marks, the undo history
// keeps the old text, and a cursor outside it stays on its line.
void CodeEditor::State::replaceChangedLines(const std::string& now, const std::string& wanted) {
  const auto oldLines = splitLines(now), newLines = splitLines(wanted);
  const std::size_t nOld = oldLines.size(), nNew = newLines.size();
  std::size_t prefix = 0;
  while (prefix < std::min(nOld, nNew) && oldLines[prefix] == newLines[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < std::min(nOld, nNew) - prefix && oldLines[nOld - 1 - suffix] == newLines[nNew - 1 - suffix]) ++suffix;

  const TextEditor::DocPos cursor = editor.GetMainCursorPosition();
  const std::size_t firstRow = editor.GetFirstVisibleRow();
  TextEditor::DocPos start(prefix, 0), end;
  std::string replacement;
  if (suffix > 0) {
    end = TextEditor::DocPos(nOld - suffix, 0);
    replacement = joinLines(newLines, prefix, nNew - suffix, true);
  } else if (prefix == nNew) {
    // Lines were cut from the end: the newline before them goes too.
    start = TextEditor::DocPos(prefix - 1, glyphCount(oldLines[prefix - 1]));
    end = TextEditor::DocPos(nOld - 1, glyphCount(oldLines[nOld - 1]));
  } else {
    end = TextEditor::DocPos(nOld - 1, glyphCount(oldLines[nOld - 1]));
    replacement = joinLines(newLines, prefix, nNew, false);
  }
  editor.ReplaceSectionText(start, end, replacement);

  TextEditor::DocPos place = cursor;
  if (cursor.line >= nOld - suffix) place.line = cursor.line + nNew - nOld;
  place.line = std::min(place.line, nNew - 1);
  editor.SetCursor(place);
  editor.ScrollToLine(firstRow, TextEditor::Scroll::alignTop);
}

void CodeEditor::State::applyMarkers() {
  editor.ClearMarkers();
  std::vector<std::size_t> withData;
  editor.IterateUserData([&](std::size_t line, void*) { withData.push_back(line); });
  for (std::size_t line : withData) editor.SetUserData(line, nullptr);
  lineData.clear();
  const int lines = int(editor.GetLineCount());
  for (const LineMarker& m : markers) {
    if (m.line < 1 || m.line > lines) continue;
    auto* existing = static_cast<LineMarker*>(editor.GetUserData(std::size_t(m.line - 1)));
    if (existing != nullptr) {
      // Two messages on one line: one mark, both messages, the worse colour.
      existing->message += "\n" + m.message;
      if (m.severity == live::Severity::Error) existing->severity = m.severity;
      continue;
    }
    lineData.push_back(std::make_unique<LineMarker>(m));
    editor.SetUserData(std::size_t(m.line - 1), lineData.back().get());
  }
  for (const auto& m : lineData) {
    editor.AddMarker(std::size_t(m->line - 1), severityColour(m->severity, 255), severityColour(m->severity, 40),
                     m->message, m->message);
  }
}

CodeEditor::CodeEditor() : s_(std::make_unique<State>()) {
  TextEditor& e = s_->editor;
  e.SetLanguage(TextEditor::Language::Glsl());
  e.SetPalette(TextEditor::GetDarkPalette());
  e.SetTabSize(4);
  e.SetInsertSpacesOnTabs(true);
  e.SetAutoIndentEnabled(true);
  e.SetShowMatchingBrackets(true);
  // Typed text stays exactly what was typed: no closing bracket appears by
  // itself, and whitespace shows as whitespace.
  e.SetCompletePairedGlyphs(false);
  e.SetShowWhitespacesEnabled(false);
  State* state = s_.get();
  e.SetTransactionCallback([state](const std::vector<TextEditor::Change>&) { state->changed = true; });
  e.SetLineDecorator(kDecorationGlyphs, [state](TextEditor::Decorator& d) {
    const auto* m = static_cast<const LineMarker*>(d.userData);
    if (m == nullptr) return;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float r = d.glyphSize.y * 0.25f;
    const ImVec2 centre(at.x + d.width * 0.5f, at.y + d.height * 0.5f);
    draw->AddCircleFilled(centre, r, severityColour(m->severity, 255));
    if (ImGui::IsMouseHoveringRect(at, ImVec2(at.x + d.width, at.y + d.height))) ImGui::SetTooltip("%s", m->message.c_str());
    // The message after the code, where the eye already is.
    const std::string code = state->editor.GetLineText(d.line);
    const auto end = state->editor.DocPos2VisPos(TextEditor::DocPos(d.line, glyphCount(code)));
    const float textLeft = at.x - ImGui::GetScrollX() +
                           float(kDecorationGlyphs + state->editor.GetTextLeftMargin()) * d.glyphSize.x;
    const float x = textLeft + float(end.column + 3) * d.glyphSize.x;
    const std::string_view firstLine = std::string_view(m->message).substr(0, m->message.find('\n'));
    draw->AddText(ImVec2(x, at.y), severityColour(m->severity, 230), firstLine.data(), firstLine.data() + firstLine.size());
  });
}

CodeEditor::~CodeEditor() = default;
CodeEditor::CodeEditor(CodeEditor&&) noexcept = default;
CodeEditor& CodeEditor::operator=(CodeEditor&&) noexcept = default;

void CodeEditor::follow(const live::EditorBuffer& buffer) {
  State& s = *s_;
  if (s.followed && buffer.diskRevision() == s.revision) return;
  if (!s.followed) {
    s.editor.SetText(buffer.text());  // the first text: no history to keep
    s.applyMarkers();
  } else if (const std::string now = s.editor.GetText(); now != buffer.text()) {
    s.replaceChangedLines(now, buffer.text());
  }
  s.followed = true;
  s.revision = buffer.diskRevision();
  s.changed = false;  // the widget now holds the buffer's text, not an edit
}

bool CodeEditor::draw(const char* id, ImVec2 size, ImFont* font) {
  s_->changed = false;
  // 0: the size stays the UI's, so the code scales with it.
  if (font != nullptr) ImGui::PushFont(font, 0.0f);
  s_->editor.Render(id, size, ImGuiChildFlags_Borders);
  if (font != nullptr) ImGui::PopFont();
  return s_->changed;
}

std::string CodeEditor::text() const { return s_->editor.GetText(); }

void CodeEditor::setMarkers(const std::vector<LineMarker>& markers) {
  if (markers == s_->markers) return;  // marks already placed have moved with the text since
  s_->markers = markers;
  s_->applyMarkers();
}

void CodeEditor::goTo(int line, int column) {
  const int lines = lineCount();
  const std::size_t l = std::size_t(std::clamp(line, 1, std::max(1, lines)) - 1);
  const std::string code = s_->editor.GetLineText(l);
  const std::size_t c = std::min(std::size_t(std::max(column, 1) - 1), glyphCount(code));
  s_->editor.SetCursor(TextEditor::DocPos(l, c));
  // Centred, so the lines before the error show too.
  s_->editor.ScrollToLine(l, TextEditor::Scroll::alignMiddle);
  s_->editor.SetFocus();
}

TextPlace CodeEditor::cursor() const {
  const auto pos = s_->editor.GetMainCursorPosition();
  return {int(pos.line) + 1, int(pos.index) + 1};
}

int CodeEditor::lineCount() const { return int(s_->editor.GetLineCount()); }
bool CodeEditor::canUndo() const { return s_->editor.CanUndo(); }
bool CodeEditor::canRedo() const { return s_->editor.CanRedo(); }
void CodeEditor::undo() { s_->editor.Undo(); }
void CodeEditor::redo() { s_->editor.Redo(); }
void CodeEditor::openFind() { s_->editor.OpenFindReplaceWindow(); }

}  // namespace ps::ui
