#include "ui/code_editor.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "editor/brackets.h"
#include "editor/editor.h"
#include "ui/code_input.h"
#include "ui/code_palette.h"
#include "ui/code_view.h"
#include "ui/find_bar.h"
#include "ui/imgui_compat.h"
#include "ui/item_record.h"

namespace ps::ui {

struct CodeEditor::State {
  editor::Editor model;
  FindBar find;
  std::uint64_t revision = 0;
  bool followed = false;
  unsigned long reported = 0;  // the model's revision the caller last saw
  std::vector<LineMarker> markers;
  bool focusNext = false;
  std::optional<int> centreLine;  // goTo's line, centred on the next draw
  bool revealCaret = false;
  double lastActivity = 0.0;
  // The bracket pair by the cursor, found again only when text or cursor change.
  unsigned long bracketRevision = ~0ul;
  editor::Pos bracketCursor{-1, -1};
  std::optional<editor::BracketPair> brackets;
  // The widest line, for the horizontal scroll range.
  unsigned long widthRevision = ~0ul;
  int widestLine = 0;

  void applyMarkers();
  void handleMouse(const CodeView& view);
  void scrollIntoView(const CodeView& view);
  void drawChild(const char* id, ImVec2 size);
  CodeLook look(bool focused);
};

namespace {

editor::Severity severityOf(live::Severity s) {
  switch (s) {
    case live::Severity::Error: return editor::Severity::Error;
    case live::Severity::Warning: return editor::Severity::Warning;
    case live::Severity::Note: return editor::Severity::Note;
  }
  return editor::Severity::Error;
}

}  // namespace

void CodeEditor::State::applyMarkers() {
  std::vector<editor::Marker> marks;
  for (const LineMarker& m : markers) marks.push_back({m.line - 1, m.column - 1, severityOf(m.severity), m.message});
  model.markers().set(std::move(marks), model.document().lineCount());
}

void CodeEditor::State::handleMouse(const CodeView& view) {
  // A button over the visible code takes the clicks, so a drag selects
  // instead of moving the window.
  ImGui::SetCursorPos(ImVec2(ImGui::GetScrollX(), ImGui::GetScrollY()));
  item::InvisibleButton("##text", ImVec2(std::max(view.size.x, 1.0f), std::max(view.size.y, 1.0f)));
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const editor::Pos at = placeAt(view, model.document(), mouse);
  if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(0)) {
    if (ImGui::IsMouseDoubleClicked(0)) model.selectWordAt(at);
    else model.setCursor(at, ImGui::GetIO().KeyShift);
    lastActivity = ImGui::GetTime();
  } else if (ImGui::IsItemActive() && ImGui::IsMouseDragging(0) && !(model.selection().head == at)) {
    model.setCursor(at, true);
    revealCaret = true;  // a drag past the edge scrolls
    lastActivity = ImGui::GetTime();
  }
}

void CodeEditor::State::scrollIntoView(const CodeView& view) {
  const ImVec2 caret = caretOffset(view, model.document(), model.selection().head);
  const float top = ImGui::GetScrollY(), left = ImGui::GetScrollX();
  if (caret.y < top) ImGui::SetScrollY(caret.y);
  else if (caret.y + view.lineHeight > top + view.size.y) ImGui::SetScrollY(caret.y + view.lineHeight - view.size.y);
  const float codeWidth = view.size.x - view.gutter - view.charWidth * 2.0f;
  const float codeX = caret.x - (view.origin.x - view.window.x + left);  // from the code's left edge
  if (codeX < 0.0f) ImGui::SetScrollX(std::max(0.0f, left + codeX - view.charWidth * 4.0f));
  else if (codeX > codeWidth) ImGui::SetScrollX(left + codeX - codeWidth + view.charWidth * 4.0f);
}

CodeLook CodeEditor::State::look(bool focused) {
  CodeLook look;
  // The caret shows for 0.6 s of every second, and always right after a key.
  look.caretOn = focused && std::fmod(ImGui::GetTime() - lastActivity, 1.0) < 0.6;
  const editor::Pos cursor = model.selection().head;
  if (bracketRevision != model.revision() || !(bracketCursor == cursor)) {
    brackets = editor::matchBracket(model.document(), model.highlighter(), cursor);
    bracketRevision = model.revision();
    bracketCursor = cursor;
  }
  look.brackets = brackets;
  return look;
}

void CodeEditor::State::drawChild(const char* id, ImVec2 size) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleColor(ImGuiCol_ChildBg, palette::kBackground);
  // No nav inputs: Tab, the arrows and Page keys belong to the code.
  ImGui::BeginChild(id, size, true, ImGuiWindowFlags_HorizontalScrollbar | ImGuiWindowFlags_NoNavInputs);
  // The keyboard comes with the next frame: this frame's keys were for
  // whatever asked for the focus (the Go to line field's Enter).
  const bool focused = ImGui::IsWindowFocused();
  if (focusNext) ImGui::SetWindowFocus();
  focusNext = false;
  const editor::Document& doc = model.document();
  const CodeView view = measureView(doc);
  handleMouse(view);
  if (focused) {
    compat::wantTextInput();
    const KeyResult keys = handleKeys(model, view.pageLines());
    if (keys.openFind) find.open(model);
    if ((keys.findNext || keys.findPrevious) && find.isOpen()) find.find(model, keys.findPrevious);
    if (compat::pressed(compat::Key::Escape)) find.close();
    if (keys.moved || keys.findNext || keys.findPrevious) {
      revealCaret = true;
      lastActivity = ImGui::GetTime();
    }
  }
  if (centreLine) ImGui::SetScrollY(std::max(0.0f, float(*centreLine) * view.lineHeight - view.size.y * 0.5f));
  else if (revealCaret) scrollIntoView(view);
  centreLine.reset();
  revealCaret = false;
  if (widthRevision != model.revision()) {
    widestLine = 0;
    for (int l = 0; l < doc.lineCount(); ++l) widestLine = std::max(widestLine, doc.lineLength(l));
    widthRevision = model.revision();
  }
  // The content's size: every line, the widest one with room for a message
  // after it, and half a view below the last line.
  ImGui::SetCursorPos(ImVec2(0, 0));
  ImGui::Dummy(ImVec2(view.gutter + view.charWidth * float(widestLine + 40),
                      float(doc.lineCount()) * view.lineHeight + view.size.y * 0.5f));
  drawCode(view, model, look(focused));
  ImGui::EndChild();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
}

CodeEditor::CodeEditor() : s_(std::make_unique<State>()) {}
CodeEditor::~CodeEditor() = default;
CodeEditor::CodeEditor(CodeEditor&&) noexcept = default;
CodeEditor& CodeEditor::operator=(CodeEditor&&) noexcept = default;

void CodeEditor::follow(const live::EditorBuffer& buffer) {
  State& s = *s_;
  if (s.followed && buffer.diskRevision() == s.revision) return;
  if (!s.followed) {
    s.model.setText(buffer.text());  // the first text: no history to keep
    s.applyMarkers();
  } else {
    s.model.replaceChangedLines(buffer.text());
  }
  s.followed = true;
  s.revision = buffer.diskRevision();
  s.reported = s.model.revision();  // the buffer holds this text: it is no edit of the user's
}

bool CodeEditor::draw(const char* id, ImVec2 size, ImFont* font) {
  State& s = *s_;
  const float top = ImGui::GetCursorPosY();
  if (s.find.draw(s.model)) s.revealCaret = true;
  const ImVec2 rest(size.x, std::max(size.y - (ImGui::GetCursorPosY() - top), ImGui::GetFrameHeight()));
  compat::pushFont(font);
  s.drawChild(id, rest);
  compat::popFont(font);
  const bool changed = s.model.revision() != s.reported;
  s.reported = s.model.revision();
  return changed;
}

std::string CodeEditor::text() const { return s_->model.text(); }

void CodeEditor::setMarkers(const std::vector<LineMarker>& markers) {
  if (markers == s_->markers) return;  // marks already placed have moved with the text since
  s_->markers = markers;
  s_->applyMarkers();
}

void CodeEditor::goTo(int line, int column) {
  const editor::Document& doc = s_->model.document();
  const int l = std::clamp(line, 1, doc.lineCount()) - 1;
  const int c = std::min(std::max(column, 1) - 1, doc.lineLength(l));
  s_->model.setCursor({l, c});
  s_->centreLine = l;  // centred, so the lines before an error show too
  s_->focusNext = true;
}

TextPlace CodeEditor::cursor() const {
  const editor::Pos p = s_->model.selection().head;
  return {p.line + 1, p.column + 1};
}

int CodeEditor::lineCount() const { return s_->model.document().lineCount(); }
bool CodeEditor::canUndo() const { return s_->model.canUndo(); }
bool CodeEditor::canRedo() const { return s_->model.canRedo(); }
void CodeEditor::undo() { s_->model.undo(); }
void CodeEditor::redo() { s_->model.redo(); }

void CodeEditor::openFind() {
  s_->find.open(s_->model);
  s_->focusNext = false;  // the keyboard goes to the query
}

}  // namespace ps::ui
