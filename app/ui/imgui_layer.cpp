#include "ui/imgui_layer.h"

#include <imgui_internal.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdlib>
#include <iostream>
#include <utility>

#include "ui/config_files.h"
#include "ui/font_files.h"
#include "ui/imgui_input.h"
#include "ui/layout_report.h"
#include "watch/atomic_write.h"

namespace ps::ui {

ImGuiLayer::ImGuiLayer(std::unique_ptr<ImGuiPlatform> platform, bool userSettings) : platform_(std::move(platform)) {
  IMGUI_CHECKVERSION();
  // ImGui keeps its context in a global of its own (the one global this
  // program accepts: every ImGui call reads it). This object is its only
  // owner, and nothing else creates or destroys one.
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // The panels' places are the layout's (ui/panel_window.h), kept in
  // layout.json; ImGui's own settings file would keep nothing of use.
  io.IniFilename = nullptr;
  ImGui::StyleColorsDark();
  baseStyle_ = ImGui::GetStyle();

  if (userSettings) {
    if (auto file = configFile("ui_scale.json")) {
      scaleFile_ = file->string();
      std::string why;
      choice_ = loadUiScale(*file, &why);
      if (!why.empty()) messages_.push_back(why);
    }
  }
  auto forced = forcedContentScale(std::getenv("PS_CONTENT_SCALE"));
  if (!forced) messages_.push_back(forced.error());
  contentScaleForced_ = forced && forced->has_value();
  contentScale_ = contentScaleForced_ ? **forced : platform_->contentScale();
  platform_->init();
  ImGui_ImplOpenGL3_Init("#version 330");
  applyScale();  // the fonts, so that a missing one is said at once
  if (const char* report = std::getenv("PS_LAYOUT_REPORT")) reportFile_ = report;
  for (const auto& m : messages_) std::cerr << "ProgrammableShading: " << m << "\n";
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  platform_->shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::loadFonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  uiFont_ = codeFont_ = nullptr;
  // PS_FONT=builtin keeps ImGui's own 13-pixel font, whose fixed metrics the
  // GUI tests that click by pixel coordinates were measured with.
  const char* choice = std::getenv("PS_FONT");
  const bool builtin = choice != nullptr && std::string(choice) == "builtin";
  // A missing font is said once, not at each change of scale.
  const bool firstLoad = appliedScale_ == 0.0f;
  const auto load = [&](const FontRequest& request, float size) -> ImFont* {
    const auto file = findFont(request);
    ImFont* font = file ? io.Fonts->AddFontFromFileTTF(file->string().c_str(), size * scale) : nullptr;
    if (!font && firstLoad) messages_.push_back(missingFontMessage(request));
    return font;
  };
  // Without the UI font, the built-in one stands in, and a null codeFont
  // means "the current font" to compat::pushFont.
  if (!builtin) uiFont_ = load(uiFontRequest(), kUiFontSize);
  if (uiFont_) {
    codeFont_ = load(codeFontRequest(), kCodeFontSize);
  } else {
    ImFontConfig config;
    config.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&config);
  }
  io.FontDefault = uiFont_;
  io.Fonts->Build();
}

void ImGuiLayer::setContentScale(float scale) {
  if (!contentScaleForced_ && scale > 0.0f) contentScale_ = scale;
}

void ImGuiLayer::setScaleChoice(const UiScaleChoice& choice) {
  if (choice == choice_) return;
  choice_ = choice;
  if (scaleFile_.empty()) return;
  if (auto saved = saveUiScale(scaleFile_, choice_); !saved) messages_.push_back("the UI scale was not kept: " + saved.error());
}

std::vector<std::string> ImGuiLayer::takeMessages() { return std::exchange(messages_, {}); }

void ImGuiLayer::applyScale() {
  const float s = scale();
  if (s == appliedScale_) return;
  // Sizes are scaled from the unscaled style each time, so that going
  // 2x -> 1x -> 2x never compounds rounding.
  ImGuiStyle& style = ImGui::GetStyle();
  style = baseStyle_;
  style.ScaleAllSizes(s);
  // ImGui 1.86 draws glyphs from an atlas baked at one size: a new scale
  // bakes a new one, so text stays sharp at 2x instead of being stretched.
  // The first atlas goes up with the backend's other objects in its first
  // NewFrame; a later one replaces the texture here, between frames.
  const bool uploaded = ImGui::GetIO().Fonts->TexID != nullptr;
  loadFonts(s);
  if (uploaded) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  appliedScale_ = s;
}

void ImGuiLayer::beginFrame() {
  applyScale();
  ImGui_ImplOpenGL3_NewFrame();
  platform_->newFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (reportFile_.empty()) return;
  // Written only when it changes, and whole (a test reads it meanwhile).
  std::string report = layoutReport(scale());
  if (report == lastReport_) return;
  if (auto written = live::writeFileAtomically(reportFile_, report); !written)
    std::cerr << "ProgrammableShading: layout report: " << written.error() << "\n";
  lastReport_ = std::move(report);
}

bool ImGuiLayer::inputQueued() const { return platform_->inputQueued() || imguiHoldsInput(); }

}  // namespace ps::ui
