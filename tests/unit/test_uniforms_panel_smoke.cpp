// The Uniforms panel's body (ui::drawUniformControls) under ImGui's null
// backend: no window, no GPU, just ImGui's frame logic and its draw lists.
// A synthetic table covers every widget kind (colour, slider, log slider,
// drag, checkbox, int slider, matrix, sampler, array, app-fed read-only,
// declared-but-unused, hidden); the tests check that frames build without
// ImGui asserting (Debian builds its library with the asserts on), that
// the draw data is not empty, that a @hidden uniform draws nothing, and
// that clicks fed through the IDE's input queue (null_imgui.h) reach the
// TimeControl and the table.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "null_imgui.h"
#include "live/time_control.h"
#include "uniforms/uniform_annotations.h"
#include "uniforms/uniform_reflection.h"
#include "uniforms/uniform_table.h"
#include "ui/uniforms_panel.h"

namespace {

using namespace ps;

// Tall enough that every widget of the synthetic table is inside the window:
// ImGui skips (and neither draws nor logs) items outside the clip rectangle.
constexpr float kDisplayWidth = 1000.0f;
constexpr float kDisplayHeight = 1600.0f;

const char* const kShaderText = R"(#version 330 core
uniform float shininess;        // @range(1, 256) @log
uniform vec3 materialDiffuse;   // @color
uniform vec4 tint;              // @color
uniform float heightAmplitude;  // @range(0, 0.2) @label(Amplitude)
uniform bool useNormalMap;
uniform int steps;              // @range(1, 16)
uniform mat3 warp;
uniform sampler2D noiseTex;
uniform vec3 offsets[4];        // @drag @step(0.01)
uniform float secretKnob;       // @hidden
uniform float unusedGain;       // @range(0, 2)
uniform mat4 mvp;
uniform float time;
)";

live::ReflectedUniform reflected(const char* name, GLenum type, int arraySize = 1, bool isArray = false) {
  live::ReflectedUniform u;
  u.name = name;
  u.type = type;
  u.arraySize = arraySize;
  u.isArray = isArray;
  u.location = 0;
  if (live::isSampler(type)) u.textureUnits.assign(std::size_t(arraySize), 3);
  return u;
}

// What a driver would report for kShaderText: everything but unusedGain,
// which the "compiler" removed. withSecret: whether secretKnob is there.
std::vector<live::ReflectedUniform> reflectedUniforms(bool withSecret = true) {
  std::vector<live::ReflectedUniform> list = {
      reflected("shininess", GL_FLOAT),        reflected("materialDiffuse", GL_FLOAT_VEC3),
      reflected("tint", GL_FLOAT_VEC4),        reflected("heightAmplitude", GL_FLOAT),
      reflected("useNormalMap", GL_BOOL),      reflected("steps", GL_INT),
      reflected("warp", GL_FLOAT_MAT3),        reflected("noiseTex", GL_SAMPLER_2D),
      reflected("offsets", GL_FLOAT_VEC3, 4, true), reflected("mvp", GL_FLOAT_MAT4),
      reflected("time", GL_FLOAT),
  };
  if (withSecret) list.push_back(reflected("secretKnob", GL_FLOAT));
  return list;
}

std::string shaderText(bool withSecret) {
  std::string text = kShaderText;
  if (!withSecret) {
    const std::string line = "uniform float secretKnob;       // @hidden\n";
    text.erase(text.find(line), line.size());
  }
  return text;
}

live::UniformTable makeTable(bool withSecret = true, bool secretHidden = true) {
  std::string text = shaderText(withSecret);
  if (withSecret && !secretHidden) text.replace(text.find("@hidden"), 7, "");
  const live::AnnotationScan scan = live::scanAnnotations({{"test.frag", text}});
  EXPECT_TRUE(scan.warnings.empty()) << scan.warnings.front().message;
  live::UniformTable table;
  table.update(reflectedUniforms(withSecret), scan);
  return table;
}

struct FrameResult {
  bool changed = false;
  int vertices = 0;
  std::string text;  // everything drawn as text, when logged
  int idStackBefore = 0;
  int idStackAfter = 0;
};

// An ImGui context with the null backend: a display size, fonts, a frame
// time. No renderer ever sees the draw data.
class UniformsPanelSmoke : public ::testing::Test {
 protected:

  // One frame: the panel's body in a window "test" that fills the display.
  // inFrame, if set, runs inside the window after the panel (for IDs).
  FrameResult frame(live::UniformTable& table, live::TimeControl& time, bool logText = false,
                    const std::function<void()>& inFrame = {}) {
    FrameResult r;
    imgui_.newFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImGui::GetIO().DisplaySize);
    ImGui::Begin("test", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
    if (logText) ImGui::LogToBuffer();
    r.idStackBefore = ImGui::GetCurrentWindow()->IDStack.Size;
    r.changed = ui::drawUniformControls(table, time, true);
    r.idStackAfter = ImGui::GetCurrentWindow()->IDStack.Size;
    if (logText) {
      r.text = GImGui->LogBuffer.c_str();
      ImGui::LogFinish();
    }
    if (inFrame) inFrame();
    ImGui::End();
    ImGui::Render();
    const ImDrawData* data = ImGui::GetDrawData();
    r.vertices = data != nullptr ? data->TotalVtxCount : 0;
    return r;
  }

  // The ID an item labelled `label` gets in the test window under the ID
  // scope `scope` (what drawUniformControls pushes around it).
  ImGuiID itemId(live::UniformTable& table, live::TimeControl& time, const char* scope, const char* label) {
    ImGuiID id = 0;
    frame(table, time, false, [&] {
      ImGui::PushID(scope);
      id = ImGui::GetID(label);
      ImGui::PopID();
    });
    return id;
  }

  // Moves the mouse over the window until ImGui says the item with this ID
  // is hovered; the position, or nullopt when no point of the window hovers it.
  // Finding the widget this way depends on nothing but its ID, not on where
  // the panel happens to lay it out.
  std::optional<ImVec2> findItem(live::UniformTable& table, live::TimeControl& time, ImGuiID id) {
    imgui_.mouseButton(0, false);
    frame(table, time);  // the release has a frame of its own: the moves below go one a frame
    // Steps well under the smallest widget (a SmallButton is one line of
    // text, 13 pixels, high).
    for (float y = 2.0f; y < kDisplayHeight; y += 5.0f) {
      for (float x = 4.0f; x < kDisplayWidth; x += 10.0f) {
        imgui_.mouseAt(x, y);
        frame(table, time);
        if (GImGui->HoveredId == id) return ImVec2(x, y);
      }
    }
    return std::nullopt;
  }

  // Press and release the left button at p, a frame each, then a frame of
  // rest with the mouse away. Returns whether any frame reported a change.
  bool click(live::UniformTable& table, live::TimeControl& time, ImVec2 p) {
    imgui_.mouseAt(p.x, p.y);
    bool changed = frame(table, time).changed;
    imgui_.mouseButton(0, true);
    changed |= frame(table, time).changed;
    imgui_.mouseButton(0, false);
    changed |= frame(table, time).changed;
    imgui_.mouseAway();
    changed |= frame(table, time).changed;
    return changed;
  }

  test::NullImGui imgui_{ImVec2(kDisplayWidth, kDisplayHeight)};
};

TEST_F(UniformsPanelSmoke, TheSyntheticTableCoversEveryWidgetKind) {
  const live::UniformTable table = makeTable();
  auto widget = [&](const char* name) {
    const auto* e = table.find(name);
    EXPECT_NE(e, nullptr) << name;
    return e != nullptr ? e->widget : live::WidgetKind::Hidden;
  };
  EXPECT_EQ(widget("materialDiffuse"), live::WidgetKind::Color);
  EXPECT_EQ(widget("tint"), live::WidgetKind::Color);
  EXPECT_EQ(widget("shininess"), live::WidgetKind::LogSlider);
  EXPECT_EQ(widget("heightAmplitude"), live::WidgetKind::Slider);
  EXPECT_EQ(widget("steps"), live::WidgetKind::Slider);
  EXPECT_EQ(widget("warp"), live::WidgetKind::Drag);
  EXPECT_EQ(widget("offsets"), live::WidgetKind::Drag);
  EXPECT_EQ(widget("useNormalMap"), live::WidgetKind::Checkbox);
  EXPECT_EQ(widget("noiseTex"), live::WidgetKind::Texture);  // a sampler2D of the shader's own
  EXPECT_EQ(widget("mvp"), live::WidgetKind::ReadOnly);
  EXPECT_EQ(widget("secretKnob"), live::WidgetKind::Hidden);
  const auto* unused = table.find("unusedGain");
  ASSERT_NE(unused, nullptr);
  EXPECT_FALSE(unused->active);
  EXPECT_EQ(table.find("time")->group, live::kGroupTime);
}

TEST_F(UniformsPanelSmoke, FramesRenderWithVerticesAndBalancedIdStack) {
  live::UniformTable table = makeTable();
  live::TimeControl time;
  const std::uint64_t revision = table.revision();
  for (int i = 0; i < 5; ++i) {
    const FrameResult r = frame(table, time);
    EXPECT_FALSE(r.changed) << "frame " << i << ": nothing was clicked";
    EXPECT_GT(r.vertices, 1000) << "frame " << i << " drew (almost) nothing";
    EXPECT_EQ(r.idStackAfter, r.idStackBefore) << "drawUniformControls left its ID stack unbalanced";
  }
  EXPECT_EQ(table.revision(), revision) << "drawing alone must not change a value";
  EXPECT_TRUE(time.playing());
}

TEST_F(UniformsPanelSmoke, LabelsReadOnlyAndUnusedUniformsShowAsText) {
  live::UniformTable table = makeTable();
  live::TimeControl time;
  frame(table, time);  // the first frame lays out; log the second
  const std::string text = frame(table, time, true).text;
  for (const char* expected : {"Material", "Height field", "Time", "Other", "Set by the app", "shininess",
                               "materialDiffuse", "Amplitude", "useNormalMap", "steps", "warp", "offsets",
                               "noiseTex", "Pause", "speed"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << "'" << expected << "' is not on the panel:\n" << text;
  }
  EXPECT_NE(text.find("mvp  set by the app"), std::string::npos) << "mvp should be shown read-only:\n" << text;
  // Without the window's slot drawer a texture slot shows the unit it has,
  // the first one after the app's normal map and probe.
  EXPECT_NE(text.find("noiseTex  unit 2"), std::string::npos) << "a sampler shows its texture unit:\n" << text;
  EXPECT_NE(text.find("unused: declared in test.frag:12"), std::string::npos)
      << "the unused uniform should say where it is declared:\n"
      << text;
}

TEST_F(UniformsPanelSmoke, HiddenUniformDrawsNothing) {
  live::TimeControl time;
  live::UniformTable hidden = makeTable(true, true);
  live::UniformTable shown = makeTable(true, false);
  live::UniformTable absent = makeTable(false);
  ASSERT_NE(hidden.find("secretKnob"), nullptr) << "hidden is not absent: the table keeps it, and applies it";

  // Two frames each, so every window has settled its size and scrollbars.
  auto settled = [&](live::UniformTable& t, bool log) {
    frame(t, time);
    return frame(t, time, log);
  };
  const int hiddenVertices = settled(hidden, false).vertices;
  const int shownVertices = settled(shown, false).vertices;
  const int absentVertices = settled(absent, false).vertices;
  EXPECT_EQ(hiddenVertices, absentVertices) << "a @hidden uniform drew something";
  EXPECT_GT(shownVertices, absentVertices) << "the comparison proves nothing if a shown uniform adds no vertices";

  EXPECT_EQ(settled(hidden, true).text.find("secretKnob"), std::string::npos);
  EXPECT_NE(settled(shown, true).text.find("secretKnob"), std::string::npos);
}

TEST_F(UniformsPanelSmoke, ClickingPauseStopsTimeAndPlayStartsIt) {
  live::UniformTable table = makeTable();
  live::TimeControl time;
  ASSERT_TRUE(time.playing());

  // The time controls push the ID "time" (ui/time_panel.cpp).
  const ImGuiID pause = itemId(table, time, "time", "Pause");
  const auto at = findItem(table, time, pause);
  ASSERT_TRUE(at.has_value()) << "no point of the window hovers the Pause button";
  EXPECT_TRUE(click(table, time, *at)) << "the click should report a change";
  EXPECT_FALSE(time.playing()) << "clicking Pause did not pause";

  const ImGuiID play = itemId(table, time, "time", "Play");
  const auto playAt = findItem(table, time, play);
  ASSERT_TRUE(playAt.has_value()) << "after pausing, the button should read Play";
  click(table, time, *playAt);
  EXPECT_TRUE(time.playing()) << "clicking Play did not resume";
}

TEST_F(UniformsPanelSmoke, ClickingResetRestoresTheDefault) {
  live::UniformTable table = makeTable();
  live::TimeControl time;
  ASSERT_TRUE(table.set("shininess", {100.0}));
  ASSERT_FALSE(table.find("shininess")->isDefault());
  const std::uint64_t before = table.revision();

  // Each entry is drawn under PushID(its name) with a "reset" button.
  const ImGuiID reset = itemId(table, time, "shininess", "reset");
  const auto at = findItem(table, time, reset);
  ASSERT_TRUE(at.has_value()) << "no point of the window hovers shininess's reset button";
  EXPECT_TRUE(click(table, time, *at));
  EXPECT_TRUE(table.find("shininess")->isDefault()) << "value " << table.find("shininess")->value.at(0);
  EXPECT_GT(table.revision(), before);
  EXPECT_FALSE(table.find("materialDiffuse")->value.empty());
}

}  // namespace
