#pragma once
// The code editor's find and replace bar (Ctrl+F): a query and its
// replacement, case and whole-word switches, Next, Previous, Replace and
// Replace all. A match found is selected in the editor.
#include <string>

#include "editor/editor.h"
#include "editor/find_replace.h"

namespace ps::ui {

class FindBar {
 public:
  // Opens the bar with the keyboard in the query, which takes the
  // selection when it is part of one line.
  void open(const editor::Editor& editor);
  bool isOpen() const { return open_; }
  void close() { open_ = false; }

  // Draws the bar above the code; true when it moved the selection (the
  // caller brings it into view). Edits show in the editor's revision.
  bool draw(editor::Editor& editor);
  // Selects the next (or previous) match from the cursor; false if none.
  bool find(editor::Editor& editor, bool backwards);

 private:
  void replaceOne(editor::Editor& editor);
  void replaceAll(editor::Editor& editor);
  int countMatches(const editor::Editor& editor);

  std::string query_, replacement_;
  editor::FindOptions options_;
  bool open_ = false;
  bool focusQuery_ = false;
  std::string status_;
  // The count shown, measured again only when the text or query changes.
  unsigned long countedRevision_ = ~0ul;
  std::string countedQuery_;
  editor::FindOptions countedOptions_;
  int count_ = 0;
};

}  // namespace ps::ui
