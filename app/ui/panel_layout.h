#pragma once
// Where the IDE's panels are: five areas in a fixed arrangement, each holding
// an ordered list of panels shown as tabs (one of them selected), and the
// Status bar across the bottom. No ImGui here: the arrangement is plain
// numbers, so it is known before the first frame (the first frame that shows
// the Viewport already has its final size), a unit test can check it, and
// the GUI tests can find a panel's controls from the window size alone.
//
//   +--------------+-----------+
//   |              | TopRight  |  Shaders
//   |  TopLeft     +-----------+
//   |  (Viewport)  | MidRight  |  Uniforms (with its Export tab)
//   +--------------+-----------+
//   |  BottomLeft  | BotRight  |  Editor
//   |  (Log)       |           |
//   +--------------+-----------+
//   | Status                   |
//   +--------------------------+
//
// The splits are kept as fractions, so a layout saved in a large window
// still gives the Viewport its share in a small one; minimum sizes in pixels
// (times the UI scale) win when the window is too small for the fractions.
// An area whose panels were all moved away takes no room.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace ps::ui {

namespace panel {  // the windows' names, as their panels Begin them
inline constexpr const char* kViewport = "Viewport";
inline constexpr const char* kLog = "Log";
inline constexpr const char* kShaders = "Shaders";
inline constexpr const char* kUniforms = "Uniforms";  // with the Export tab
inline constexpr const char* kEditor = "Editor";
inline constexpr const char* kStatus = "Status";
}  // namespace panel

// The panels that live in areas (the Status bar has its own place).
enum class Panel { Viewport, Log, Shaders, Uniforms, Editor };
inline constexpr std::size_t kPanelCount = 5;
const char* panelName(Panel p);
std::optional<Panel> panelNamed(std::string_view name);

enum class Area { TopLeft, BottomLeft, TopRight, MiddleRight, BottomRight };
inline constexpr std::size_t kAreaCount = 5;
// In words, for the "Move to" menu and for the layout file.
const char* areaName(Area a);
std::optional<Area> areaNamed(std::string_view name);

struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
  bool operator==(const PanelRect&) const = default;
};

struct AreaPanels {
  std::vector<Panel> panels;  // in tab order
  std::size_t selected = 0;   // index into panels
  bool operator==(const AreaPanels&) const = default;
};

// The four splits, each the first side's share of the length the split
// divides (less the separator between its sides).
enum class Split { Columns, Left, RightTop, Right };
inline constexpr std::size_t kSplitCount = 4;

struct PanelLayout {
  std::array<AreaPanels, kAreaCount> areas;
  float columns = 0.58f;  // the left column's share of the width
  float left = 0.66f;     // TopLeft's share of the left column
  // TopRight's share of the right column; none: as tall as the Shaders
  // panel's rows (kShadersHeight, times the UI scale) up to kShadersShare of
  // the column, until the user drags that splitter.
  std::optional<float> rightTop;
  float right = 0.5f;  // MiddleRight's share of the column below TopRight
  bool operator==(const PanelLayout&) const = default;
};

inline constexpr float kShadersHeight = 190.0f;
inline constexpr float kShadersShare = 0.4f;
inline constexpr float kMinAreaWidth = 160.0f;  // times the UI scale
inline constexpr float kMinAreaHeight = 60.0f;

PanelLayout defaultPanelLayout();

// What the rectangles follow: the window's work area (below the menu bar),
// the Status bar's height and the UI scale.
struct LayoutFrame {
  PanelRect work;
  float statusHeight = 0;
  float uiScale = 1.0f;
};

// A draggable line between two sides of a split.
struct Splitter {
  Split split = Split::Columns;
  bool vertical = true;  // a vertical line: it moves left and right
  PanelRect gap;         // the separator between the two sides
  float start = 0;       // where the first side starts (x or y)
  float length = 0;      // what the two sides share, less the separator
  float minFirst = 0, minSecond = 0;
};

struct LayoutRects {
  std::array<PanelRect, kAreaCount> areas;  // empty areas: zero size
  PanelRect status;
  std::vector<Splitter> splitters;  // only between two areas with panels
  float separator = 0;
};

// The separator between two areas: 2 pixels at a scale of 1, as docking had.
float separatorSize(float uiScale);
LayoutRects layoutRects(const PanelLayout& layout, const LayoutFrame& frame);

// The split's new share for the pointer at `pointer` (x for a vertical
// splitter, y for a horizontal one), clamped by the minimum sizes.
void dragSplitter(PanelLayout& layout, const Splitter& splitter, float pointer);

Area areaOf(const PanelLayout& layout, Panel p);
// The panel is its area's selected tab, so it is drawn.
bool isShown(const PanelLayout& layout, Panel p);
void selectPanel(PanelLayout& layout, Panel p);
// Appends p to `to`'s tabs and selects it there; false when it was there.
bool movePanel(PanelLayout& layout, Panel p, Area to);

// Each panel's rectangle (its area's, tab bar included; zero for a panel
// that is not shown) and the Status bar's: what the GUI tests click by.
struct PanelRects {
  PanelRect viewport, log, shaders, uniforms, editor, status;
};
PanelRects panelRects(const PanelLayout& layout, const LayoutFrame& frame);

}  // namespace ps::ui
