// Texture slots without GL: the @texture, @filter, @wrap and @srgb
// annotations (uniforms/texture_annotations.h), `--set NAME=FILE`, the
// table's texture entries and their units, presets that carry images, and
// images dropped on a slot (ui/file_drop.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/texture_sampling.h"
#include "live/user_textures.h"
#include "render/scene_textures.h"
#include "shader/diagnostics.h"
#include "ui/file_drop.h"
#include "uniforms/preset.h"
#include "uniforms/uniform_annotations.h"
#include "uniforms/uniform_table.h"

namespace {

using namespace ps::live;

AnnotationScan scan(const std::string& text) { return scanAnnotations({{"shaders/wood.frag", text}}); }

std::string warningsText(const AnnotationScan& s) {
  std::string out;
  for (const auto& w : s.warnings) out += formatDiagnostic(w) + "\n";
  return out;
}

ReflectedUniform U(const std::string& name, GLenum type) {
  ReflectedUniform u;
  u.name = name;
  u.type = type;
  u.location = 0;
  if (isSampler(type)) u.textureUnits = {0};
  return u;
}

TEST(TextureAnnotations, AllFourOnASampler2D) {
  const auto s = scan("uniform sampler2D wood; // @texture(\"tex/wood.png\") @filter(nearest) @wrap(mirror) @srgb\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  const UniformAnnotation* a = s.find("wood");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->texture, "tex/wood.png");
  EXPECT_TRUE(a->annotated());
  const ps::TextureSampling sampling = a->sampling();
  EXPECT_EQ(sampling.filter, ps::TextureFilter::Nearest);
  EXPECT_EQ(sampling.wrap, ps::TextureWrap::Mirror);
  EXPECT_TRUE(sampling.srgb);
}

TEST(TextureAnnotations, DefaultsAreMipmapRepeatAndValuesAsStored) {
  const auto s = scan("uniform sampler2D plain;\nuniform sampler2D lin; // @filter(linear) @wrap(clamp)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(s.find("plain")->sampling(), ps::TextureSampling{});
  EXPECT_FALSE(s.find("plain")->annotated());
  EXPECT_EQ(s.find("lin")->sampling().filter, ps::TextureFilter::Linear);
  EXPECT_EQ(s.find("lin")->sampling().wrap, ps::TextureWrap::Clamp);
  EXPECT_FALSE(s.find("lin")->sampling().srgb);
}

TEST(TextureAnnotations, BadOnesAreWarningsInWordsAndIgnored) {
  const auto s = scan(
      "uniform sampler2D a; // @texture(wood.png)\n"
      "uniform sampler2D b; // @filter(cubic) @wrap(tile)\n"
      "uniform sampler2D c; // @texture @filter @srgb(yes)\n"
      "uniform vec3 d; // @texture(\"x.png\")\n"
      "uniform sampler2D normalMap; // @wrap(clamp)\n"
      "uniform sampler2D e; // @texture(\"\")\n");
  const std::string text = warningsText(s);
  for (const char* expected : {
           "shaders/wood.frag:1:25: warning: @texture(wood.png) takes a file name in double quotes, e.g. "
           "@texture(\"wood.png\"); ignored",
           "shaders/wood.frag:2:25: warning: @filter(cubic): the filter is nearest, linear or mipmap; ignored",
           "@wrap(tile): the wrap mode is repeat, clamp or mirror; ignored",
           "@texture needs a file name, e.g. @texture(\"wood.png\"); ignored",
           "@filter needs one of nearest, linear, mipmap, e.g. @filter(nearest); ignored",
           "@srgb takes no arguments; (yes) ignored",
           "shaders/wood.frag:4:20: warning: @texture, @filter, @wrap and @srgb need a sampler2D; d is vec3; ignored",
           "normalMap's image is the app's (the Textures section); ignored",
           "@texture(\"\") names no file; ignored",
       }) {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "\nin:\n" << text;
  }
  EXPECT_TRUE(s.find("a")->texture.empty());
  EXPECT_EQ(s.find("b")->sampling(), ps::TextureSampling{});
  EXPECT_TRUE(s.find("c")->srgb) << "@srgb(yes) still counts, its argument is what is ignored";
  EXPECT_TRUE(s.find("d")->texture.empty());
  EXPECT_FALSE(s.find("normalMap")->wrap);
}

TEST(TextureAnnotations, TheDefaultIsRelativeToTheDeclaringFile) {
  UniformTable t;
  t.update({U("wood", GL_SAMPLER_2D), U("abs", GL_SAMPLER_2D)},
           scan("uniform sampler2D wood; // @texture(\"../images/wood.png\")\n"
                "uniform sampler2D abs; // @texture(\"/data/a.exr\")\n"));
  EXPECT_EQ(annotatedTexture(*t.find("wood")), std::filesystem::path("images/wood.png"));
  EXPECT_EQ(annotatedTexture(*t.find("abs")), std::filesystem::path("/data/a.exr"));
}

TEST(TextureSampling, NamesRoundTripAndSrgbDecodes) {
  for (auto f : {ps::TextureFilter::Nearest, ps::TextureFilter::Linear, ps::TextureFilter::Mipmap})
    EXPECT_EQ(ps::textureFilterNamed(ps::textureFilterName(f)), f);
  for (auto w : {ps::TextureWrap::Repeat, ps::TextureWrap::Clamp, ps::TextureWrap::Mirror})
    EXPECT_EQ(ps::textureWrapNamed(ps::textureWrapName(w)), w);
  EXPECT_FALSE(ps::textureFilterNamed("Nearest"));
  EXPECT_FLOAT_EQ(ps::srgbToLinear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(ps::srgbToLinear(1.0f), 1.0f);
  EXPECT_NEAR(ps::srgbToLinear(0.5f), 0.21404f, 1e-5f);
  EXPECT_NEAR(ps::srgbToLinear(0.04f), 0.04f / 12.92f, 1e-7f);
}

TEST(TextureSetArgument, NameAndFile) {
  auto parsed = parseTextureSetArgument("wood=textures/my wood.png");
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->first, "wood");
  EXPECT_EQ(parsed->second, std::filesystem::path("textures/my wood.png"));
  EXPECT_EQ(setArgumentName(" wood =x.png"), "wood");
  EXPECT_EQ(setArgumentName("wood"), "");
  EXPECT_EQ(parseTextureSetArgument("wood").error(), "--set wood: expected NAME=FILE, e.g. --set wood=textures/wood.png");
  EXPECT_EQ(parseTextureSetArgument("wood= ").error(), "--set wood= : no image file after '='");
  EXPECT_EQ(parseTextureSetArgument("=a.png").error(), "--set =a.png: the uniform name before '=' is missing");
}

TEST(TextureSlotsInTheTable, EachSampler2DIsASlotWithItsOwnUnit) {
  UniformTable t;
  t.update({U("wood", GL_SAMPLER_2D), U("normalMap", GL_SAMPLER_2D), U("sky", GL_SAMPLER_CUBE), U("noise", GL_SAMPLER_2D)},
           scan("uniform sampler2D wood;\nuniform sampler2D noise;\n"));
  EXPECT_EQ(t.find("wood")->widget, WidgetKind::Texture);
  EXPECT_EQ(t.find("noise")->widget, WidgetKind::Texture);
  EXPECT_EQ(t.find("normalMap")->widget, WidgetKind::ReadOnly);
  EXPECT_EQ(t.find("sky")->widget, WidgetKind::Sampler);
  EXPECT_EQ(t.find("wood")->value, std::vector<double>{double(ps::render::kFirstUserTextureUnit)});
  EXPECT_EQ(t.find("noise")->value, std::vector<double>{double(ps::render::kFirstUserTextureUnit + 1)});
  // @hidden hides the slot, not the image: it is still a slot with a unit.
  UniformTable hidden;
  hidden.update({U("wood", GL_SAMPLER_2D), U("grain", GL_SAMPLER_2D)},
                scan("uniform sampler2D wood; // @hidden\nuniform sampler2D grain;\n"));
  EXPECT_EQ(hidden.find("wood")->widget, WidgetKind::Hidden);
  EXPECT_TRUE(isTextureSlot(*hidden.find("wood")));
  EXPECT_EQ(hidden.find("grain")->value, std::vector<double>{double(ps::render::kFirstUserTextureUnit + 1)});
  EXPECT_EQ(t.set("wood", {5}).error(),
            "wood is a sampler2D: it takes an image file (--set wood=FILE, or Open... in the Uniforms panel), not numbers");
}

TEST(TextureSlotsInPresets, AnImageTravelsAsFileAndHash) {
  UniformTable t;
  t.update({U("wood", GL_SAMPLER_2D), U("gain", GL_FLOAT)}, scan("uniform sampler2D wood;\nuniform float gain;\n"));
  const std::string json = presetJson(t, {{"wood", "tex/wood.png", "fnv1a64:00000000000000ff"}});
  EXPECT_NE(json.find("\"wood\": {\n    \"texture\": \"tex/wood.png\",\n    \"hash\": \"fnv1a64:00000000000000ff\""),
            std::string::npos)
      << json;
  EXPECT_EQ(presetJson(t).find("wood"), std::string::npos) << "a slot without an image is left out";

  const PresetLoad load = applyPresetJson(json, "p.json", t);
  EXPECT_TRUE(load.ok()) << (load.problems.empty() ? "" : load.problems[0]);
  ASSERT_EQ(load.textures.size(), 1u);
  EXPECT_EQ(load.textures[0].uniform, "wood");
  EXPECT_EQ(load.textures[0].file, std::filesystem::path("tex/wood.png"));
  EXPECT_EQ(load.textures[0].hash, "fnv1a64:00000000000000ff");

  const PresetLoad bad = applyPresetJson(R"({"wood": {"file": "x.png"}})", "p.json", t);
  ASSERT_EQ(bad.problems.size(), 1u);
  EXPECT_EQ(bad.problems[0],
            "p.json: wood: a texture slot is {\"texture\": \"FILE\", \"hash\": \"...\"}, and this one names no file");
}

TEST(TextureSlotsInPresets, SavedPathsAreRelativeToThePresetAndReadBackWhole) {
  const auto dir = std::filesystem::temp_directory_path() / ("ps_texture_preset_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "tex");
  UniformTable t;
  t.update({U("wood", GL_SAMPLER_2D)}, scan("uniform sampler2D wood;\n"));
  ASSERT_TRUE(savePreset(dir / "a.preset.json", t, {{"wood", dir / "tex" / "wood.png", ""}}));
  std::ifstream in(dir / "a.preset.json");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"texture\": \"tex/wood.png\""), std::string::npos) << text;
  const PresetLoad load = loadPreset(dir / "a.preset.json", t);
  ASSERT_EQ(load.textures.size(), 1u);
  EXPECT_EQ(load.textures[0].file, (dir / "tex" / "wood.png").lexically_normal());
  std::filesystem::remove_all(dir);
}

TEST(TextureSlotDrops, AnImageOnASlotGoesToItsUniform) {
  ps::ui::DropTargets targets;
  targets.textureSlots.push_back({"wood", {0, 100, 300, 200}});
  targets.textureSlots.push_back({"noise", {0, 200, 300, 300}});
  auto steps = ps::ui::routeDrop({"/x/a.png", "/x/b.png"}, 10, 250, targets);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].what, ps::ui::DropStep::What::SetUserTexture);
  EXPECT_EQ(steps[0].uniform, "noise");
  EXPECT_EQ(steps[1].what, ps::ui::DropStep::What::Message);
  steps = ps::ui::routeDrop({"/x/a.png"}, 10, 50, targets);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].what, ps::ui::DropStep::What::Message);
  EXPECT_NE(steps[0].message.find("drop it on a sampler2D's texture slot"), std::string::npos) << steps[0].message;
}

}  // namespace
