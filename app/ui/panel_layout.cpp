#include "ui/panel_layout.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

namespace ps::ui {

namespace {

constexpr std::array<const char*, kPanelCount> kPanelNames = {panel::kViewport, panel::kLog, panel::kShaders,
                                                              panel::kUniforms, panel::kEditor};
constexpr std::array<const char*, kAreaCount> kAreaNames = {"top left", "bottom left", "top right", "middle right",
                                                            "bottom right"};

std::size_t areaIndex(Area a) { return std::size_t(a); }

// A side's minimum size along and across the split, in pixels; zero for a
// side without panels, which takes no room.
struct MinSize {
  float along = 0, across = 0;
};

// Where a split puts its first side: `share` of what the two sides share,
// in whole pixels, unless that leaves either side below its minimum; when
// even the minimums do not fit, they share the room in their proportion.
float firstSide(float share, float length, float minFirst, float minSecond) {
  if (length <= 0.0f) return 0.0f;
  if (minFirst + minSecond > length) return std::floor(length * minFirst / (minFirst + minSecond));
  return std::floor(std::clamp(std::floor(length * share), minFirst, length - minSecond));
}

class Builder {
 public:
  Builder(const PanelLayout& layout, const LayoutFrame& frame) : layout_(layout), frame_(frame) {
    out_.separator = separatorSize(frame.uiScale);
  }
  LayoutRects build();

 private:
  bool used(Area a) const { return !layout_.areas[areaIndex(a)].panels.empty(); }
  // Along: its height, as the areas are stacked in their columns.
  MinSize areaMin(Area a) const {
    if (!used(a)) return {};
    return {kMinAreaHeight * frame_.uiScale, kMinAreaWidth * frame_.uiScale};
  }
  // Areas one above the other: their heights add up, with a separator
  // between two used ones; the widest sets the width.
  MinSize stackMin(std::initializer_list<Area> areas) const {
    MinSize m;
    for (Area a : areas) {
      const MinSize b = areaMin(a);
      const float sep = m.along > 0 && b.along > 0 ? out_.separator : 0.0f;
      m = {m.along + sep + b.along, std::max(m.across, b.across)};
    }
    return m;
  }
  // Splits `r` into two along x (vertical) or y, and records a splitter
  // when both sides are used; a side without panels gets nothing.
  std::pair<PanelRect, PanelRect> split(PanelRect r, Split s, bool vertical, float share, bool firstUsed,
                                        bool secondUsed, MinSize minA, MinSize minB);

  const PanelLayout& layout_;
  const LayoutFrame& frame_;
  LayoutRects out_;
};

std::pair<PanelRect, PanelRect> Builder::split(PanelRect r, Split s, bool vertical, float share, bool firstUsed,
                                               bool secondUsed, MinSize minA, MinSize minB) {
  const float size = vertical ? r.width : r.height;
  if (!firstUsed || !secondUsed) {
    const PanelRect none{r.x, r.y, 0.0f, 0.0f};
    return firstUsed ? std::pair{r, none} : std::pair{none, r};
  }
  const float length = std::max(0.0f, size - out_.separator);
  const float first = firstSide(share, length, minA.along, minB.along);
  const float second = length - first;
  PanelRect a = r, b = r, gap = r;
  if (vertical) {
    a.width = first;
    gap = {r.x + first, r.y, out_.separator, r.height};
    b = {r.x + first + out_.separator, r.y, second, r.height};
  } else {
    a.height = first;
    gap = {r.x, r.y + first, r.width, out_.separator};
    b = {r.x, r.y + first + out_.separator, r.width, second};
  }
  out_.splitters.push_back({s, vertical, gap, vertical ? r.x : r.y, length, minA.along, minB.along});
  return {a, b};
}

LayoutRects Builder::build() {
  const PanelRect w = frame_.work;
  const float sep = out_.separator;
  const float bodyH = std::max(0.0f, w.height - sep - frame_.statusHeight);
  out_.status = {w.x, w.y + bodyH + sep, w.width, frame_.statusHeight};
  const PanelRect body{w.x, w.y, w.width, bodyH};
  const bool leftUsed = used(Area::TopLeft) || used(Area::BottomLeft);
  const bool rightUsed = used(Area::TopRight) || used(Area::MiddleRight) || used(Area::BottomRight);
  // Columns: each column's minimum width is its widest area's.
  const MinSize leftMin = stackMin({Area::TopLeft, Area::BottomLeft});
  const MinSize rightMin = stackMin({Area::TopRight, Area::MiddleRight, Area::BottomRight});
  const auto [left, right] = split(body, Split::Columns, true, layout_.columns, leftUsed, rightUsed,
                                   {leftMin.across, leftMin.along}, {rightMin.across, rightMin.along});
  const auto [tl, bl] = split(left, Split::Left, false, layout_.left, used(Area::TopLeft), used(Area::BottomLeft),
                              areaMin(Area::TopLeft), areaMin(Area::BottomLeft));
  out_.areas[areaIndex(Area::TopLeft)] = tl;
  out_.areas[areaIndex(Area::BottomLeft)] = bl;
  // TopRight's default: tall enough for the Shaders panel's rows, and no
  // more than its share of the body when the window is short.
  const float shadersH = std::floor(std::min(kShadersHeight * frame_.uiScale, bodyH * kShadersShare));
  const float rightTopShare =
      layout_.rightTop ? *layout_.rightTop : (shadersH + 0.5f) / std::max(1.0f, bodyH - sep);
  const bool belowUsed = used(Area::MiddleRight) || used(Area::BottomRight);
  const auto [tr, below] = split(right, Split::RightTop, false, rightTopShare, used(Area::TopRight), belowUsed,
                                 areaMin(Area::TopRight), stackMin({Area::MiddleRight, Area::BottomRight}));
  const auto [mr, br] = split(below, Split::Right, false, layout_.right, used(Area::MiddleRight),
                              used(Area::BottomRight), areaMin(Area::MiddleRight),
                              areaMin(Area::BottomRight));
  out_.areas[areaIndex(Area::TopRight)] = tr;
  out_.areas[areaIndex(Area::MiddleRight)] = mr;
  out_.areas[areaIndex(Area::BottomRight)] = br;
  return out_;
}

}  // namespace

const char* panelName(Panel p) { return kPanelNames[std::size_t(p)]; }

std::optional<Panel> panelNamed(std::string_view name) {
  for (std::size_t i = 0; i < kPanelCount; ++i)
    if (name == kPanelNames[i]) return Panel(i);
  return std::nullopt;
}

const char* areaName(Area a) { return kAreaNames[areaIndex(a)]; }

std::optional<Area> areaNamed(std::string_view name) {
  for (std::size_t i = 0; i < kAreaCount; ++i)
    if (name == kAreaNames[i]) return Area(i);
  return std::nullopt;
}

PanelLayout defaultPanelLayout() {
  PanelLayout l;
  l.areas[areaIndex(Area::TopLeft)].panels = {Panel::Viewport};
  l.areas[areaIndex(Area::BottomLeft)].panels = {Panel::Log};
  l.areas[areaIndex(Area::TopRight)].panels = {Panel::Shaders};
  l.areas[areaIndex(Area::MiddleRight)].panels = {Panel::Uniforms};
  l.areas[areaIndex(Area::BottomRight)].panels = {Panel::Editor};
  return l;
}

float separatorSize(float uiScale) { return std::max(1.0f, std::floor(2.0f * uiScale)); }

LayoutRects layoutRects(const PanelLayout& layout, const LayoutFrame& frame) { return Builder(layout, frame).build(); }

void dragSplitter(PanelLayout& layout, const Splitter& s, float pointer) {
  if (s.length <= 0.0f) return;
  // The pointer holds the separator by its middle. Half a pixel inside the
  // whole number, so that the share gives the same pixel back.
  const float wanted = std::floor(pointer - s.start - 0.5f * (s.vertical ? s.gap.width : s.gap.height));
  const float first = firstSide((wanted + 0.5f) / s.length, s.length, s.minFirst, s.minSecond);
  const float share = (first + 0.5f) / s.length;
  switch (s.split) {
    case Split::Columns: layout.columns = share; break;
    case Split::Left: layout.left = share; break;
    case Split::RightTop: layout.rightTop = share; break;
    case Split::Right: layout.right = share; break;
  }
}

Area areaOf(const PanelLayout& layout, Panel p) {
  for (std::size_t i = 0; i < kAreaCount; ++i) {
    const auto& panels = layout.areas[i].panels;
    if (std::find(panels.begin(), panels.end(), p) != panels.end()) return Area(i);
  }
  return Area::TopLeft;  // a layout from parseLayout holds every panel: not reached
}

bool isShown(const PanelLayout& layout, Panel p) {
  const AreaPanels& a = layout.areas[areaIndex(areaOf(layout, p))];
  return a.selected < a.panels.size() && a.panels[a.selected] == p;
}

void selectPanel(PanelLayout& layout, Panel p) {
  AreaPanels& a = layout.areas[areaIndex(areaOf(layout, p))];
  a.selected = std::size_t(std::find(a.panels.begin(), a.panels.end(), p) - a.panels.begin());
}

bool movePanel(PanelLayout& layout, Panel p, Area to) {
  const Area from = areaOf(layout, p);
  if (from == to) return false;
  AreaPanels& source = layout.areas[areaIndex(from)];
  const auto at = std::find(source.panels.begin(), source.panels.end(), p);
  const std::size_t removed = std::size_t(at - source.panels.begin());
  source.panels.erase(at);
  // The tab left of a removed selected one takes its place, as docking did.
  if (source.selected > removed || (source.selected == removed && removed > 0)) --source.selected;
  AreaPanels& target = layout.areas[areaIndex(to)];
  target.panels.push_back(p);
  target.selected = target.panels.size() - 1;
  return true;
}

PanelRects panelRects(const PanelLayout& layout, const LayoutFrame& frame) {
  const LayoutRects r = layoutRects(layout, frame);
  const auto rect = [&](Panel p) { return isShown(layout, p) ? r.areas[areaIndex(areaOf(layout, p))] : PanelRect{}; };
  return {rect(Panel::Viewport), rect(Panel::Log),    rect(Panel::Shaders),
          rect(Panel::Uniforms), rect(Panel::Editor), r.status};
}

}  // namespace ps::ui
