#pragma once
// The Log's rows that are not the build's diagnostics: a scene's other
// objects that did not build or were dropped, images and textures that did
// not load, what did not apply at the start, the OBJ file's problems, and
// the latest export. One list, in the panel's order, read by the panel that
// draws it (ui/log_panel.cpp) and by the item map that the GUI tests read,
// so the two cannot tell different stories.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "shader/diagnostics.h"
#include "ui/workspace.h"

namespace ps::ui {

struct LogRow {
  const char* kind = "";  // the severity column's word: "object", "image", "texture", "warning", "mesh", "export"
  live::Severity severity = live::Severity::Error;
  std::string text;  // the message column, as shown
  std::optional<std::size_t> object;  // an object's row: a click selects that object
};

std::vector<LogRow> otherLogRows(const Workspace& ws);

}  // namespace ps::ui
