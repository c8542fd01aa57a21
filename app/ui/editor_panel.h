#pragma once
#include "ui/workspace.h"

namespace ps::ui {

// The in-app editor: a tab per open file (close button, a dot while it has
// unsaved edits), the code editor (GLSL highlighting, line numbers, marks on
// the lines the build complained about, undo and redo, find and replace,
// auto-indent, bracket matching), Ctrl+S to save (atomically, through the
// same watcher path as an outside edit), Ctrl+G to go to a line, and the
// conflict bar when the file changed on disk under unsaved edits: Overwrite,
// Reload from disk or Show the difference. No save writes over a change on
// disk without one of those answers.
void drawEditorPanel(Workspace& ws);

}  // namespace ps::ui
