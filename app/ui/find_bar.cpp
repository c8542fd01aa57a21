#include "ui/find_bar.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/imgui_compat.h"
#include "ui/item_record.h"

namespace ps::ui {

void FindBar::open(const editor::Editor& editor) {
  const editor::Selection& s = editor.selection();
  if (!s.empty() && s.start().line == s.end().line) query_ = editor.selectedText();
  open_ = true;
  focusQuery_ = true;
  status_.clear();
}

bool FindBar::find(editor::Editor& editor, bool backwards) {
  const editor::Selection& s = editor.selection();
  const auto found = backwards ? editor::findPrevious(editor.document(), query_, s.start(), options_)
                               : editor::findNext(editor.document(), query_, s.end(), options_);
  status_ = found ? "" : "not found";
  if (found) editor.select({found->start, found->end});
  return found.has_value();
}

void FindBar::replaceOne(editor::Editor& editor) {
  const editor::Selection& s = editor.selection();
  if (editor::isMatch(editor.document(), s.range(), query_, options_)) editor.replaceRanges({s.range()}, replacement_);
  find(editor, false);
}

void FindBar::replaceAll(editor::Editor& editor) {
  const auto all = editor::findAll(editor.document(), query_, options_);
  editor.replaceRanges(all, replacement_);
  status_ = std::to_string(all.size()) + " replaced";
}

int FindBar::countMatches(const editor::Editor& editor) {
  const bool same = countedRevision_ == editor.revision() && countedQuery_ == query_ &&
                    countedOptions_.caseSensitive == options_.caseSensitive &&
                    countedOptions_.wholeWord == options_.wholeWord;
  if (!same) {
    count_ = int(editor::findAll(editor.document(), query_, options_).size());
    countedRevision_ = editor.revision();
    countedQuery_ = query_;
    countedOptions_ = options_;
  }
  return count_;
}

bool FindBar::draw(editor::Editor& editor) {
  if (!open_) return false;
  bool moved = false;
  const float field = ImGui::GetFontSize() * 14.0f;
  ImGui::PushID("find bar");
  if (focusQuery_) ImGui::SetKeyboardFocusHere();
  focusQuery_ = false;
  ImGui::SetNextItemWidth(field);
  if (item::InputTextWithHint("##find", "Find", &query_, ImGuiInputTextFlags_EnterReturnsTrue)) {
    moved = find(editor, ImGui::GetIO().KeyShift);
    focusQuery_ = true;  // Enter again finds the next one
  }
  const bool queryActive = ImGui::IsItemActive();
  ImGui::SameLine();
  if (item::Button("Next")) moved = find(editor, false);
  ImGui::SameLine();
  if (item::Button("Previous")) moved = find(editor, true);
  ImGui::SameLine();
  item::Checkbox("Match case", &options_.caseSensitive);
  ImGui::SameLine();
  item::Checkbox("Whole word", &options_.wholeWord);
  ImGui::SetNextItemWidth(field);
  item::InputTextWithHint("##replace", "Replace with", &replacement_);
  const bool replaceActive = ImGui::IsItemActive();
  ImGui::SameLine();
  if (item::Button("Replace")) {
    replaceOne(editor);
    moved = true;
  }
  ImGui::SameLine();
  if (item::Button("Replace all")) {
    replaceAll(editor);
    moved = true;
  }
  ImGui::SameLine();
  if (item::Button("Close") || ((queryActive || replaceActive) && compat::pressed(compat::Key::Escape))) open_ = false;
  ImGui::SameLine();
  std::string shown = status_;
  if (shown.empty() && !query_.empty()) {
    const int n = countMatches(editor);
    shown = std::to_string(n) + (n == 1 ? " match" : " matches");
  }
  ImGui::TextDisabled("%s", shown.c_str());
  ImGui::PopID();
  return moved;
}

}  // namespace ps::ui
