#pragma once
// For tests of "nothing is cut off": with PS_LAYOUT_REPORT=file set, the
// IDE writes after each frame that changed it a JSON report of every
// window ImGui drew: its place, its size, how far its contents reach past
// what it shows (ImGui's scroll range), whether it has scroll bars, and so
// whether anything in it is clipped with no way to scroll to it. A row
// that neither wraps nor scrolls shows up as clippedX; a window that does
// not fit the screen as offscreen.
#include <string>

namespace ps::ui {

// The report for the frame ImGui has just rendered.
std::string layoutReport(float uiScale);

}  // namespace ps::ui
