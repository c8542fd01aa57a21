#pragma once
// One splitter of the panel layout on screen: a window a few pixels wide over
// the separator between two areas, holding an invisible button. The
// separator is a subtle line that lights up under the pointer, which takes
// the resize cursor; a drag moves the split (clamped by the areas' minimum
// sizes) as the pointer goes.
#include "ui/panel_layout.h"

namespace ps::ui {

// True when a drag of it ended this frame: the time to save the layout.
bool drawSplitterBar(const Splitter& splitter, float uiScale, PanelLayout& layout);

}  // namespace ps::ui
