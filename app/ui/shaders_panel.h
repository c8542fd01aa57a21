#pragma once
#include "ui/workspace.h"

namespace ps::ui {

// What the panel asks of the rest of the IDE this frame.
enum class ShadersPanelRequest { None, BrowseVertex, BrowseFragment };

// Per stage: the file, its state (ok, or N errors), and a way to edit it or
// choose another file (by path, or "..." for the Open dialog, which the
// caller shows); the last reload with its compile+link time and latency; a
// reload button; how files are watched.
ShadersPanelRequest drawShadersPanel(Workspace& ws);

}  // namespace ps::ui
