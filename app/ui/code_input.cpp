#include "ui/code_input.h"

#include <imgui.h>

#include "editor/utf8.h"
#include "ui/imgui_compat.h"

namespace ps::ui {

namespace {

using compat::Key;
using compat::pressed;
using editor::Motion;

struct Modifiers {
  bool ctrl, shift, alt;
};

void movementKeys(editor::Editor& e, Modifiers m, int pageLines) {
  struct Binding {
    Key key;
    Motion plain, withCtrl;
  };
  constexpr Binding kBindings[] = {
      {Key::Left, Motion::Left, Motion::WordLeft},          {Key::Right, Motion::Right, Motion::WordRight},
      {Key::Up, Motion::Up, Motion::Up},                    {Key::Down, Motion::Down, Motion::Down},
      {Key::PageUp, Motion::PageUp, Motion::PageUp},        {Key::PageDown, Motion::PageDown, Motion::PageDown},
      {Key::Home, Motion::LineStart, Motion::DocumentStart}, {Key::End, Motion::LineEnd, Motion::DocumentEnd}};
  for (const Binding& b : kBindings) {
    if (!pressed(b.key)) continue;
    e.move(m.ctrl ? b.withCtrl : b.plain, m.shift, pageLines);
  }
}

void shortcutKeys(editor::Editor& e, Modifiers m, KeyResult& result) {
  if (pressed(Key::A)) e.selectAll();
  if (pressed(Key::C) && !e.selection().empty()) compat::setClipboard(e.selectedText());
  if (pressed(Key::X) && !e.selection().empty()) {
    compat::setClipboard(e.selectedText());
    e.deleteSelection();
  }
  if (pressed(Key::V)) e.paste(compat::clipboard());
  if (pressed(Key::Z)) m.shift ? e.redo() : e.undo();
  if (pressed(Key::Y)) e.redo();
  if (pressed(Key::F)) result.openFind = true;
}

void editingKeys(editor::Editor& e, Modifiers m) {
  if (pressed(Key::Backspace)) e.backspace();
  if (pressed(Key::Delete)) e.deleteForward();
  if (pressed(Key::Enter) || pressed(Key::KeypadEnter)) e.newline();
  if (pressed(Key::Tab)) m.shift ? e.unindent() : e.indent();
}

}  // namespace

KeyResult handleKeys(editor::Editor& e, int pageLines) {
  const ImGuiIO& io = ImGui::GetIO();
  const Modifiers m{io.KeyCtrl, io.KeyShift, io.KeyAlt};
  const unsigned long revision = e.revision();
  const editor::Selection before = e.selection();
  KeyResult result;
  movementKeys(e, m, pageLines);
  if (m.ctrl && !m.alt) shortcutKeys(e, m, result);
  else editingKeys(e, m);
  if (pressed(Key::F3)) (m.shift ? result.findPrevious : result.findNext) = true;
  // Ctrl without Alt is a shortcut, not text (AltGr arrives as Ctrl+Alt).
  if (!(m.ctrl && !m.alt)) {
    for (const ImWchar c : io.InputQueueCharacters) {
      if (c >= 32 && c != 127) e.type(editor::encode(char32_t(c)));
    }
  }
  result.moved = e.revision() != revision || !(e.selection() == before);
  return result;
}

}  // namespace ps::ui
