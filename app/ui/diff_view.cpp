#include "ui/diff_view.h"

#include <TextDiff.h>
#include <imgui.h>

#include "ui/wrap_row.h"

namespace ps::ui {

struct DiffView::State {
  TextDiff diff;
  bool open = true;
};

DiffView::DiffView(const std::string& disk, const std::string& mine) : s_(std::make_unique<State>()) {
  s_->diff.SetLanguage(TextEditor::Language::Glsl());
  s_->diff.SetPalette(TextEditor::GetDarkPalette());
  s_->diff.SetSideBySideMode(true);
  s_->diff.SetShowWhitespacesEnabled(false);
  s_->diff.SetText(disk, mine);
}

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
    if (ImGui::Button("Overwrite with mine")) answer = Answer::Overwrite;
    row.next(ImGui::CalcTextSize("Reload from disk").x);
    if (ImGui::Button("Reload from disk")) answer = Answer::Reload;
    row.next(ImGui::CalcTextSize("Close").x);
    if (ImGui::Button("Close")) answer = Answer::Close;
    if (font != nullptr) ImGui::PushFont(font, 0.0f);
    s_->diff.Render("##diff", ImGui::GetContentRegionAvail(), ImGuiChildFlags_Borders);
    if (font != nullptr) ImGui::PopFont();
  }
  ImGui::End();
  if (!s_->open) answer = Answer::Close;
  return answer;
}

}  // namespace ps::ui
