#include "ui/diff_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "editor/highlighter.h"
#include "editor/line_diff.h"
#include "ui/code_palette.h"
#include "ui/code_text.h"
#include "ui/imgui_compat.h"
#include "ui/item_record.h"
#include "ui/wrap_row.h"

namespace ps::ui {

namespace {

using Kind = editor::DiffRun::Kind;

// One row of the two columns: a line of either text, or none (-1) where
// the other side has lines this one lacks.
struct Row {
  int left = -1, right = -1;
  bool changed = false;
};

std::vector<Row> rowsOf(const std::vector<editor::DiffRun>& runs) {
  std::vector<Row> rows;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const editor::DiffRun& r = runs[i];
    if (r.kind == Kind::Equal) {
      for (int k = 0; k < r.count; ++k) rows.push_back({r.oldStart + k, r.newStart + k, false});
      continue;
    }
    // Removed lines beside the added lines that took their place.
    const editor::DiffRun* added = r.kind == Kind::Added ? &r : nullptr;
    const editor::DiffRun* removed = r.kind == Kind::Removed ? &r : nullptr;
    if (removed && i + 1 < runs.size() && runs[i + 1].kind == Kind::Added) added = &runs[++i];
    const int n = std::max(removed ? removed->count : 0, added ? added->count : 0);
    for (int k = 0; k < n; ++k) {
      rows.push_back({removed && k < removed->count ? removed->oldStart + k : -1,
                      added && k < added->count ? added->newStart + k : -1, true});
    }
  }
  return rows;
}

struct Side {
  editor::Document doc;
  editor::Highlighter tokens;
  explicit Side(const std::string& text) : doc(text) { tokens.reset(doc); }
};

void drawCell(ImDrawList* draw, Side& side, int line, ImVec2 at, float width, float height, ImU32 band, float gutter) {
  const float textY = at.y + (height - ImGui::GetFontSize()) * 0.5f;
  if (line < 0) {
    draw->AddRectFilled(at, ImVec2(at.x + width, at.y + height), palette::kNoLine);
    return;
  }
  if (band != 0) draw->AddRectFilled(at, ImVec2(at.x + width, at.y + height), band);
  const std::string number = std::to_string(line + 1);
  const float numberX = at.x + gutter - ImGui::CalcTextSize("0").x - ImGui::CalcTextSize(number.c_str()).x;
  draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(numberX, textY), palette::kLineNumber, number.c_str());
  draw->PushClipRect(ImVec2(at.x + gutter, at.y), ImVec2(at.x + width, at.y + height), true);
  drawTokens(draw, ImVec2(at.x + gutter, textY), side.doc.line(line), side.tokens.tokens(side.doc, line));
  draw->PopClipRect();
}

}  // namespace

struct DiffView::State {
  Side disk, mine;
  std::vector<Row> rows;
  bool open = true;

  State(const std::string& d, const std::string& m) : disk(d), mine(m) {
    rows = rowsOf(editor::diffLines(editor::splitLines(d), editor::splitLines(m)));
  }
  void drawRows();
};

// Both texts in one scrolling child, the disk's on the left; only the rows
// in view are drawn.
void DiffView::State::drawRows() {
  ImGui::PushStyleColor(ImGuiCol_ChildBg, palette::kBackground);
  ImGui::BeginChild("##diff", ImGui::GetContentRegionAvail(), true);
  const ImVec2 window = ImGui::GetWindowPos(), size = ImGui::GetContentRegionAvail();
  const float height = std::floor(ImGui::GetFontSize() * 1.3f), half = std::floor(size.x * 0.5f);
  const float gutter = ImGui::CalcTextSize("0").x * float(digits(int(rows.size())) + 2);
  const float scroll = ImGui::GetScrollY();
  ImGui::Dummy(ImVec2(size.x, float(rows.size()) * height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const int first = std::max(0, int(scroll / height));
  const int last = std::min(int(rows.size()) - 1, int((scroll + size.y) / height));
  for (int i = first; i <= last; ++i) {
    const Row& r = rows[std::size_t(i)];
    const float y = window.y + float(i) * height - scroll;
    drawCell(draw, disk, r.left, ImVec2(window.x, y), half - 2.0f, height, r.changed ? palette::kRemoved : 0, gutter);
    drawCell(draw, mine, r.right, ImVec2(window.x + half + 2.0f, y), size.x - half - 2.0f, height,
             r.changed ? palette::kAdded : 0, gutter);
  }
  draw->AddLine(ImVec2(window.x + half, window.y), ImVec2(window.x + half, window.y + size.y), palette::kGutterEdge);
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

DiffView::DiffView(const std::string& disk, const std::string& mine) : s_(std::make_unique<State>(disk, mine)) {}

DiffView::~DiffView() = default;

DiffView::Answer DiffView::draw(const std::string& fileName, ImFont* font) {
  Answer answer = Answer::None;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x * 0.8f, vp->WorkSize.y * 0.7f), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  const std::string title = "Difference: " + fileName + "###difference";
  if (ImGui::Begin(title.c_str(), &s_->open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::TextWrapped("Left: the file on disk now. Right: your unsaved text. Added lines are green, removed red.");
    WrapRow row;
    row.next(ImGui::CalcTextSize("Overwrite with mine").x);
    if (item::Button("Overwrite with mine")) answer = Answer::Overwrite;
    row.next(ImGui::CalcTextSize("Reload from disk").x);
    if (item::Button("Reload from disk")) answer = Answer::Reload;
    row.next(ImGui::CalcTextSize("Close").x);
    if (item::Button("Close")) answer = Answer::Close;
    compat::pushFont(font);
    s_->drawRows();
    compat::popFont(font);
  }
  ImGui::End();
  if (!s_->open) answer = Answer::Close;
  return answer;
}

}  // namespace ps::ui
