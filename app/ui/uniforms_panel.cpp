#include "ui/uniforms_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "ui/imgui_compat.h"
#include "ui/item_record.h"
#include "uniforms/preset.h"
#include "watch/content_hash.h"
#include "ui/panel_window.h"
#include "ui/fixed_function_panel.h"
#include "ui/texture_slot.h"
#include "ui/time_panel.h"
#include "ui/uniform_widgets.h"

namespace ps::ui {

namespace {

std::string valueText(const live::UniformEntry& e) {
  std::string out;
  for (std::size_t i = 0; i < e.value.size() && i < 16; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, i == 0 ? "%.3g" : ", %.3g", e.value[i]);
    out += buf;
  }
  return out.empty() ? "(set each frame)" : out;
}

// One uniform: its widget(s), a reset button, and why it is greyed out.
bool drawEntry(live::UniformTable& table, const live::UniformEntry& e, const TextureSlotDrawer& textureSlot) {
  if (e.widget == live::WidgetKind::Hidden) return false;
  ImGui::PushID(e.name.c_str());
  bool changed = false;
  if (!e.active) ImGui::BeginDisabled();
  const bool slot = e.widget == live::WidgetKind::Texture;
  if (slot && textureSlot) {
    changed |= textureSlot(e);
  } else if (e.widget == live::WidgetKind::ReadOnly || e.widget == live::WidgetKind::Sampler || slot) {
    ImGui::Text("%s  %s", e.label.c_str(), e.widget != live::WidgetKind::ReadOnly ? ("unit " + valueText(e)).c_str()
                                                                                  : "set by the app");
  } else {
    std::vector<double> values = e.value;
    const bool fold = e.isArray && e.arraySize > 1;
    if (!fold || ImGui::TreeNode("elements", "%s[%d]", e.label.c_str(), e.arraySize)) {
      for (int i = 0; i < e.arraySize; ++i) changed |= drawUniformWidget(e, values, i);
      if (fold) ImGui::TreePop();
    }
    if (changed) (void)table.set(e.name, values);  // widgets keep the arity, so this cannot fail
    ImGui::SameLine();
    if (item::SmallButton("reset") && !e.isDefault()) changed |= table.resetToDefault(e.name).ok();
  }
  if (!e.active) {
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", e.inactiveReason.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("(unused: %s)", e.inactiveReason.c_str());
  }
  if (!e.note.empty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "%s", e.note.c_str());
  ImGui::PopID();
  return changed;
}

bool drawPresets(Workspace& ws) {
  auto& shaders = ws.scene->shaders();
  if (ws.presetField.text.empty()) ws.presetField.text = live::presetPathFor(shaders.sources().fragment).string();
  ImGui::SetNextItemWidth(-120.0f);
  item::InputText("##preset", &ws.presetField.text);
  ImGui::SameLine();
  bool changed = false;
  if (item::Button("Save")) {
    auto saved = live::savePreset(ws.presetField.text, shaders.uniforms(), ws.scene->textureChoices());
    ws.presetField.error = saved ? "saved " + ws.presetField.text : saved.error();
  }
  ImGui::SameLine();
  if (item::Button("Load")) {
    const auto loaded = live::loadPreset(ws.presetField.text, shaders.uniforms());
    ws.presetField.error.clear();
    for (const auto& p : loaded.problems) ws.presetField.error += p + "\n";
    for (const auto& t : loaded.textures) {
      if (auto bound = ws.reloader->setUserTexture(t.uniform, t.file); !bound)
        ws.presetField.error += ws.presetField.text + ": " + bound.error() + "\n";
      else if (!t.hash.empty() && live::fileHashText(t.file) != t.hash)
        ws.presetField.error += t.uniform + "'s image " + t.file.string() + " has changed since the preset was saved\n";
    }
    if (ws.presetField.error.empty())
      ws.presetField.error = "loaded " + std::to_string(loaded.applied.size()) + " values" +
                             (loaded.textures.empty() ? "" : " and " + std::to_string(loaded.textures.size()) + " images");
    changed = true;
  }
  if (!ws.presetField.error.empty()) ImGui::TextWrapped("%s", ws.presetField.error.c_str());
  return changed;
}

// The images behind the two samplers, as thumbnails, each with a field to
// load another file into it.
constexpr std::pair<live::TextureSlot, const char*> kTextureSlots[] = {
    {live::TextureSlot::NormalMap, "normalMap (unit 0)"}, {live::TextureSlot::LightProbe, "lightProbe (unit 1)"}};

// Under the light probe: make a mirror-ball probe of an equirectangular
// image (ui/probe_conversion.h); finishProbeConversion loads it.
void drawProbeConversion(Workspace& ws) {
  if (ws.probeConversion.running()) {
    ImGui::TextDisabled("making a mirror-ball probe...");
    return;
  }
  if (item::SmallButton("Make a mirror-ball probe")) {
    const auto source = ws.scene->texturePath(live::TextureSlot::LightProbe);
    if (auto started = ws.probeConversion.start(source, ws.wake); !started) ws.textureFields[1].error = started.error();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Turns this equirectangular image (twice as wide as it is tall) into the mirror-ball probe\n"
                      "lightprobe.frag reads, saves it next to it as %s, and loads it here",
                      mirrorBallNameFor(ws.scene->texturePath(live::TextureSlot::LightProbe)).filename().string().c_str());
}

// drops: where each field is drawn, thumbnail to Load button, as a drop
// target for images.
void drawTextures(Workspace& ws, DropTargets* drops) {
  for (std::size_t i = 0; i < 2; ++i) {
    const auto [slot, label] = kTextureSlots[i];
    PathField& field = ws.textureFields[i];
    ImGui::PushID(int(i));
    const ImVec2 topLeft = ImGui::GetCursorScreenPos();
    const auto& textures = ws.scene->textures();
    const unsigned id = slot == live::TextureSlot::NormalMap ? textures.normalMap.id() : textures.lightProbe.id();
    // As tall as the label, the field and a line of error, at any UI scale.
    const float side = 2.5f * ImGui::GetFrameHeightWithSpacing();
    ImGui::Image(compat::textureRef(id), ImVec2(side, side), ImVec2(0, 1), ImVec2(1, 0));
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::TextUnformatted(label);
    if (field.text.empty()) field.text = ws.scene->texturePath(slot).string();
    ImGui::SetNextItemWidth(-60.0f);
    const bool entered = item::InputText("##file", &field.text, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (item::Button("Load") || entered) loadTextureField(ws, i, field.text);
    if (!field.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%s", field.error.c_str());
    // The thumbnail is the placeholder in both of these cases; say why.
    const live::TextureState state = ws.scene->textureState(slot);
    if (state == live::TextureState::Loading) ImGui::TextDisabled("loading...");
    if (state == live::TextureState::Unused) ImGui::TextDisabled("not sampled by these shaders; read when one is");
    if (slot == live::TextureSlot::LightProbe) drawProbeConversion(ws);
    ImGui::EndGroup();
    if (drops) {
      // Only the part on screen: a field scrolled out of view takes no drops.
      const ImVec2 windowMin = ImGui::GetWindowPos();
      const ImVec2 windowMax(windowMin.x + ImGui::GetWindowWidth(), windowMin.y + ImGui::GetWindowHeight());
      const float bottom = std::max(ImGui::GetItemRectMax().y, topLeft.y + side);
      const ScreenRect r{std::max(topLeft.x, windowMin.x), std::max(topLeft.y, windowMin.y), windowMax.x,
                         std::min(bottom, windowMax.y)};
      if (r.maxY > r.minY) drops->textureFields[i] = r;
    }
    ImGui::PopID();
  }
}

}  // namespace

bool drawUniformControls(live::UniformTable& table, live::TimeControl& time, bool shaderUsesTime,
                         const TextureSlotDrawer& textureSlot) {
  bool changed = false;
  // Leave room for each widget's label and its reset button.
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  bool timeShown = false;
  for (const std::string& group : table.groups()) {
    if (!item::CollapsingHeader(group.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
    if (group == live::kGroupTime) {
      changed |= drawTimeControls(time, shaderUsesTime);
      timeShown = true;
    }
    for (const auto& e : table.entries()) {
      if (e.group == group) changed |= drawEntry(table, e, textureSlot);
    }
  }
  // The clock is there even for a shader that ignores it, so it can be
  // paused before switching to one that animates.
  if (!timeShown && item::CollapsingHeader(live::kGroupTime)) changed |= drawTimeControls(time, shaderUsesTime);
  ImGui::PopItemWidth();
  return changed;
}

bool finishProbeConversion(Workspace& ws) {
  auto finished = ws.probeConversion.takeFinished();
  if (!finished) return false;
  if (!*finished) {
    ws.textureFields[1].error = finished->error();
    return true;
  }
  loadTextureField(ws, 1, (**finished).string());
  return true;
}

void loadTextureField(Workspace& ws, std::size_t i, const std::string& file) {
  PathField& field = ws.textureFields[i];
  field.text = file;
  auto loaded = ws.reloader->setTextureFile(kTextureSlots[i].first, field.text);
  field.error = loaded ? "" : loaded.error();
}

bool drawUniformsPanel(Workspace& ws, live::TimeControl& time, DropTargets* drops, render::SceneParams* fixedFunction) {
  if (drops) *drops = {};
  bool changed = false;
  if (ImGui::Begin(panel::kUniforms, nullptr, kPanelWindowFlags)) {
    auto& shaders = ws.scene->shaders();
    const std::uint64_t before = ws.scene->texturesRevision();
    changed |= drawUniformControls(shaders.uniforms(), time, shaders.program().has("time"),
                                   [&](const live::UniformEntry& e) {
                                     drawTextureSlot(ws, e, drops);
                                     return ws.scene->texturesRevision() != before;
                                   });
    if (fixedFunction != nullptr && shaders.program().readsFixedFunctionState())
      changed |= drawFixedFunctionState(*fixedFunction);
    if (item::CollapsingHeader("Textures")) drawTextures(ws, drops);
    if (item::CollapsingHeader("Presets")) changed |= drawPresets(ws);
  }
  ImGui::End();
  return changed;
}

}  // namespace ps::ui
