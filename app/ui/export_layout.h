#pragma once
// Where the Export tab puts its controls. The tab lays its rows out on a
// fixed grid so that they stay put whatever the format or the messages
// say; the GUI test (tests/gui/test_export_panel.cpp) finds them from these
// numbers and the window's fixed layout, without reading the screen.
namespace ps::ui::export_layout {

// Rows from the top of the tab's contents, each one frame high.
inline constexpr int kRowFile = 0;
inline constexpr int kRowFormat = 1;       // the format in words
inline constexpr int kRowFormatOptions = 2;
inline constexpr int kRowSize = 3;         // Viewport | 2x viewport | Custom
inline constexpr int kRowCustomSize = 4;
inline constexpr int kRowSupersample = 5;  // 1x | 2x | 4x
inline constexpr int kRowSource = 6;       // Scene only | With UI, Transparent
inline constexpr int kRowRecord = 7;       // Relative | Full paths | None: what the image's record tells
inline constexpr int kRowExport = 8;       // the Export button, Overwrite
inline constexpr int kRowOutcome = 9;      // what the last export did

// The controls of a row start after its label, at kLabelColumn pixels from
// the window's left edge; choices sit kSlotWidth apart from there.
inline constexpr float kLabelColumn = 92.0f;
inline constexpr float kSlotWidth = 108.0f;
inline constexpr float kExportButtonWidth = 76.0f;  // starts at the window's padding

}  // namespace ps::ui::export_layout
