#include "ui/log_rows.h"

namespace ps::ui {

std::vector<LogRow> otherLogRows(const Workspace& ws) {
  using live::Severity;
  std::vector<LogRow> rows;
  // A scene's other objects that do not build: the table shows the
  // selected object's build, and these say where else to look.
  for (std::size_t i = 0; i < ws.objects.size(); ++i) {
    const Workspace::ObjectRow& o = ws.objects[i];
    if (i == ws.selectedObject) continue;
    if (!o.builds)
      rows.push_back({"object", Severity::Error,
                      "'" + o.name + "' failed to build; click here to select it and see its messages", i});
    else if (o.dropped)
      rows.push_back({"object", Severity::Error,
                      "'" + o.name + "' was too slow for the watchdog: the fallback draws it until it builds again; "
                                     "click here to select it",
                      i});
  }
  for (const auto& e : ws.imageErrors) rows.push_back({"image", Severity::Error, e, {}});
  // A texture slot's image that does not load: the shader reads its last
  // good image (or black) meanwhile, so it is a warning.
  for (const auto& e : ws.scene->userTextureErrors()) rows.push_back({"texture", Severity::Warning, e, {}});
  for (const auto& w : ws.warnings) rows.push_back({"warning", Severity::Warning, w, {}});
  // The OBJ file's: an error (it did not load) or a warning (what it lacks).
  for (const auto& m : ws.meshMessages)
    rows.push_back({"mesh", ws.meshFailed ? Severity::Error : Severity::Warning, m, {}});
  if (!ws.exportNote.empty())
    rows.push_back({"export", ws.exportFailed ? Severity::Error : Severity::Note, ws.exportNote, {}});
  return rows;
}

}  // namespace ps::ui
