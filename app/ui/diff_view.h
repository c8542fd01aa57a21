#pragma once
// "Show the difference": what the disk holds beside what the editor holds,
// side by side, with the changed lines coloured (our line diff,
// editor/line_diff.h). It shows the two texts as they were when it opened, so it does
// not jump while the user reads it; reopening takes the current ones.
#include <memory>
#include <string>

struct ImFont;

namespace ps::ui {

class DiffView {
 public:
  DiffView(const std::string& disk, const std::string& mine);
  ~DiffView();
  DiffView(const DiffView&) = delete;
  DiffView& operator=(const DiffView&) = delete;

  enum class Answer { None, Overwrite, Reload, Close };
  // Draws the window; the user's answer, if any, this frame.
  // The texts are drawn in `font` (null: the current one), the editor's.
  Answer draw(const std::string& fileName, ImFont* font);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ps::ui
