#include "ui/dock_layout.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>

namespace ps::ui {

PanelRects defaultLayout(PanelRect work, float statusHeight, float separator, float uiScale) {
  using namespace dock_layout;
  PanelRects r;
  // Each split leaves `separator` between its two sides; the first side gets
  // a whole number of pixels and the second the rest, as ImGui does.
  const float bodyH = work.height - separator - statusHeight;
  r.status = {work.x, work.y + bodyH + separator, work.width, statusHeight};
  const float leftW = std::floor((work.width - separator) * kLeftShare);
  const float rightW = work.width - separator - leftW;
  const float columnH = bodyH - separator;
  const float viewportH = std::floor(columnH * kViewportShare);
  r.viewport = {work.x, work.y, leftW, viewportH};
  r.log = {work.x, work.y + viewportH + separator, leftW, columnH - viewportH};
  const float rightX = work.x + leftW + separator;
  const float shadersH = std::floor(std::min(kShadersHeight * uiScale, bodyH * kShadersShare));
  r.shaders = {rightX, work.y, rightW, shadersH};
  const float belowY = work.y + shadersH + separator, belowH = columnH - shadersH;
  const float uniformsH = std::floor((belowH - separator) * kUniformsShare);
  r.uniforms = {rightX, belowY, rightW, uniformsH};
  r.editor = {rightX, belowY + uniformsH + separator, rightW, belowH - separator - uniformsH};
  return r;
}

float statusPanelHeight() { return ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().WindowPadding.y; }

namespace {

// Splits `parent` (whose size along the split is `size`) so that its first
// side (top or left) is `first` pixels. ImGui truncates size * ratio, so the
// ratio aims half a pixel inside the whole number. The new node goes toward
// `dir`; the other side keeps the parent's role, and the viewport, which
// every split below leaves on the other side, stays the central node: it is
// the one that grows and shrinks with the window.
void split(ImGuiID parent, ImGuiDir dir, float first, float size, ImGuiID* atDir, ImGuiID* other) {
  const float avail = size - ImGui::GetStyle().DockingSeparatorSize;
  const float firstShare = (first + 0.5f) / avail;
  const bool newIsFirst = dir == ImGuiDir_Up || dir == ImGuiDir_Left;
  ImGui::DockBuilderSplitNode(parent, dir, newIsFirst ? firstShare : 1.0f - firstShare, atDir, other);
}

void buildDefault(ImGuiID dockspace, const ImRect& work) {
  const float sep = ImGui::GetStyle().DockingSeparatorSize;
  const PanelRects r = defaultLayout({work.Min.x, work.Min.y, work.GetWidth(), work.GetHeight()}, statusPanelHeight(), sep,
                                     ImGui::GetStyle().FontScaleDpi);
  ImGui::DockBuilderRemoveNode(dockspace);
  ImGui::DockBuilderAddNode(dockspace, ImGuiDockNodeFlags_DockSpace);
  ImGui::DockBuilderSetNodePos(dockspace, work.Min);
  ImGui::DockBuilderSetNodeSize(dockspace, work.GetSize());
  ImGuiID body = 0, status = 0, left = 0, right = 0, viewport = 0, log = 0, shaders = 0, below = 0, uniforms = 0,
          editor = 0;
  const float bodyH = r.status.y - sep - work.Min.y;
  split(dockspace, ImGuiDir_Down, bodyH, work.GetHeight(), &status, &body);
  split(body, ImGuiDir_Right, r.viewport.width, work.GetWidth(), &right, &left);
  split(left, ImGuiDir_Down, r.viewport.height, bodyH, &log, &viewport);
  split(right, ImGuiDir_Up, r.shaders.height, bodyH, &shaders, &below);
  split(below, ImGuiDir_Up, r.uniforms.height, r.editor.y + r.editor.height - r.uniforms.y, &uniforms, &editor);
  ImGui::DockBuilderDockWindow(panel::kViewport, viewport);
  ImGui::DockBuilderDockWindow(panel::kLog, log);
  ImGui::DockBuilderDockWindow(panel::kShaders, shaders);
  ImGui::DockBuilderDockWindow(panel::kUniforms, uniforms);
  ImGui::DockBuilderDockWindow(panel::kEditor, editor);
  ImGui::DockBuilderDockWindow(panel::kStatus, status);
  // A status bar, not a panel: no tab to show over one line of text.
  if (ImGuiDockNode* node = ImGui::DockBuilderGetNode(status))
    node->SetLocalFlags(node->LocalFlags | ImGuiDockNodeFlags_NoTabBar);
  ImGui::DockBuilderFinish(dockspace);
}

}  // namespace

void DockLayout::keepAlive() {
  ImGui::DockSpace(ImGui::GetID("ProgrammableShading dockspace"), ImVec2(0.0f, 0.0f), ImGuiDockNodeFlags_KeepAliveOnly);
}

void DockLayout::draw() {
  auto* viewport = static_cast<ImGuiViewportP*>(ImGui::GetMainViewport());
  const ImGuiID dockspace = ImGui::GetID("ProgrammableShading dockspace");
  // The area below this frame's menu bar. DockSpaceOverViewport would use
  // WorkPos, which holds last frame's (none, on the first frame): the panels
  // would sit a menu bar higher for a frame, and a click queued before the
  // first frame would land on the wrong control.
  const ImRect work = viewport->GetBuildWorkRect();
  // No node: neither this run nor imgui.ini has a layout yet.
  if (resetRequested_ || ImGui::DockBuilderGetNode(dockspace) == nullptr) {
    buildDefault(dockspace, work);
    resetRequested_ = false;
  }
  ImGui::SetNextWindowPos(work.Min);
  ImGui::SetNextWindowSize(work.GetSize());
  ImGui::SetNextWindowViewport(viewport->ID);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
  const ImGuiWindowFlags host = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize |
                                ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoDocking |
                                ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNavFocus |
                                ImGuiWindowFlags_NoSavedSettings |
                                // The panels cover it, and the frame is cleared to the same colour
                                // (render::clearWindowFramebuffer) for any gap between them: its
                                // background would be a second fill of the whole window, a
                                // third of the panels' cost on llvmpipe (bench/README.md).
                                ImGuiWindowFlags_NoBackground;
  ImGui::Begin("##dockspace host", nullptr, host);
  ImGui::PopStyleVar(3);
  ImGui::DockSpace(dockspace, ImVec2(0.0f, 0.0f));
  ImGui::End();
}

}  // namespace ps::ui
