// The inputs the program feeds every shader besides the scene (the shader
// contract's resolution, frame and mouse), read back from what a shader
// wrote into its colour, the mouse also through the window's SceneView at a
// drag's preview size; that each contract uniform is set once per draw;
// and gl::Program's typed setters, read back from GL.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/shader_session.h"
#include "render/plane.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "render/shader_mouse.h"
#include "render/still_render.h"
#include "run_program.h"
#include "shader/program_builder.h"
#include "ui/scene_view.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using test::GlTest;

using test::kFullScreenVertex;

constexpr const char* kResolutionAndFrame = R"(#version 330 core
uniform vec2 resolution;
uniform int frame;
out vec4 colour;
void main() { colour = vec4(resolution, float(frame), 1.0); }
)";

constexpr const char* kMouse = R"(#version 330 core
uniform vec4 mouse;
out vec4 colour;
void main() { colour = mouse; }
)";

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out) << "cannot write " << file;
}

// The value every pixel holds; a failure naming the first pixel that
// differs from the top-left one.
glm::dvec4 uniformPixel(const ps::Image& image) {
  EXPECT_FALSE(image.empty());
  if (image.empty()) return glm::dvec4(-1.0);
  const glm::dvec4 first = test::pixel(image, 0, 0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (test::pixel(image, x, y) != first) {
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") differs from pixel (0, 0)";
        return first;
      }
    }
  }
  return first;
}

class ShaderInputs : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    plane_.emplace(render::GpuMesh::upload(render::makePlane(1)));
    textures_.normalMap = test::flatNormalMap();
    textures_.lightProbe = render::solidTexture(0.0f, 0.0f, 0.0f, 1.0f);
  }

  std::optional<gl::Program> build(const char* fragment) {
    auto built = live::buildProgramFromText(kFullScreenVertex, "inputs.vert", fragment, "inputs.frag");
    EXPECT_TRUE(built.ok()) << built.report();
    if (!built.ok()) return std::nullopt;
    return std::move(*built.program);
  }

  render::FrameInputs inputs(const gl::Program& program) {
    return {program, *plane_, camera_, params_, textures_};
  }

  ps::Image draw(const render::FrameInputs& in, int width, int height) {
    auto target = render::RenderTarget::create(width, height, 0);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    render::drawFrame(in, *target);
    return target->readPixels();
  }

  std::optional<render::GpuMesh> plane_;
  render::SceneTextures textures_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
};

TEST_F(ShaderInputs, ResolutionIsTheTargetsSizeInPixels) {
  auto program = build(kResolutionAndFrame);
  ASSERT_TRUE(program);
  for (const auto& [w, h] : {std::pair{64, 48}, std::pair{37, 91}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const glm::dvec4 p = uniformPixel(draw(inputs(*program), w, h));
    EXPECT_EQ(p.x, w);
    EXPECT_EQ(p.y, h);
  }
}

TEST_F(ShaderInputs, EveryTileOfAStillSeesTheWholeImagesResolution) {
  auto program = build(kResolutionAndFrame);
  ASSERT_TRUE(program);
  OutputSpec output;
  output.width = 40;
  output.height = 30;
  output.samples = 0;
  const int maxTile = 16;  // 3 x 2 tiles, the last ones cut short
  for (int supersample : {1, 2}) {
    SCOPED_TRACE("supersample " + std::to_string(supersample));
    output.supersample = supersample;
    auto image = render::renderStill(inputs(*program), output, {}, maxTile);
    ASSERT_TRUE(image) << image.error();
    const glm::dvec4 p = uniformPixel(*image);
    EXPECT_EQ(p.x, 40 * supersample);  // the drawn size: what gl_FragCoord counts in
    EXPECT_EQ(p.y, 30 * supersample);
    EXPECT_EQ(p.z, 0.0) << "a still is frame 0";
  }
}

TEST_F(ShaderInputs, FrameCountsTheDrawsSinceTheProgramWasBuilt) {
  const fs::path dir = fs::temp_directory_path() / ("ps_shader_inputs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_TRUE(fs::create_directories(dir));
  const live::ProgramSources files{dir / "inputs.vert", dir / "inputs.frag"};
  ASSERT_NO_FATAL_FAILURE(writeText(files.vertex, kFullScreenVertex));
  ASSERT_NO_FATAL_FAILURE(writeText(files.fragment, kResolutionAndFrame));
  live::ShaderSession session(files);
  ASSERT_TRUE(session.reload("start").ok) << session.lastOutcome().report();

  auto drawnFrame = [&] {
    render::FrameInputs in = inputs(session.program());
    in.frame = session.nextFrame();
    return uniformPixel(draw(in, 8, 8)).z;
  };
  for (int i = 0; i < 4; ++i) EXPECT_EQ(drawnFrame(), i);

  // A new build starts again from 0...
  ASSERT_NO_FATAL_FAILURE(writeText(files.fragment, std::string(kResolutionAndFrame) + "// edited\n"));
  ASSERT_TRUE(session.reload(files.fragment.string()).ok) << session.lastOutcome().report();
  EXPECT_EQ(drawnFrame(), 0);
  EXPECT_EQ(drawnFrame(), 1);
  // ...a failed one leaves the same program on screen, still counting.
  ASSERT_NO_FATAL_FAILURE(writeText(files.fragment, "#version 330 core\nvoid main() { broken }\n"));
  ASSERT_FALSE(session.reload(files.fragment.string()).ok);
  EXPECT_EQ(drawnFrame(), 2);
  fs::remove_all(dir);
}

TEST_F(ShaderInputs, MouseIsTheGivenInputStateAsShadertoysIMouse) {
  auto program = build(kMouse);
  ASSERT_TRUE(program);
  render::ShaderMouse mouse;
  render::FrameInputs in = inputs(*program);
  in.mouse = mouse.value();
  EXPECT_EQ(uniformPixel(draw(in, 8, 8)), glm::dvec4(0.0));

  mouse.press({12.5f, 7.5f});
  mouse.move({20.0f, 9.0f});
  in.mouse = mouse.value();
  EXPECT_EQ(uniformPixel(draw(in, 8, 8)), glm::dvec4(20.0, 9.0, 12.5, 7.5));

  mouse.release();
  in.mouse = mouse.value();
  EXPECT_EQ(uniformPixel(draw(in, 8, 8)), glm::dvec4(20.0, 9.0, -12.5, -7.5));
}

std::string rgba(glm::vec4 v) {
  return std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ", " + std::to_string(v.w);
}

// What a drawn SceneView shows, every texel of its texture (GL's order:
// bottom row first; all are compared alike).
std::vector<glm::vec4> shownTexels(const ui::SceneView& view, int width, int height) {
  std::vector<glm::vec4> out(std::size_t(width) * std::size_t(height), glm::vec4(-1.0f));
  glBindTexture(GL_TEXTURE_2D, view.textureId());
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, out.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return out;
}

// A drag's preview is 1/divisor of each side and gl_FragCoord counts its
// pixels, so the shader's mouse must be in those pixels too, or a shader
// drawing at the mouse draws divisor times too far from the corner.
TEST_F(ShaderInputs, APreviewSeesTheMouseInItsOwnSmallerPixels) {
  auto program = build(kMouse);
  ASSERT_TRUE(program);
  render::FrameInputs in = inputs(*program);
  in.mouse = {40.0f, 24.0f, -12.0f, -8.0f};  // a release at (40, 24) after a press at (12, 8)
  live::SceneInputs scene;
  scene.width = 64;
  scene.height = 48;
  scene.floatColour = true;  // half floats hold these values exactly
  scene.mouse = in.mouse;
  for (const int divisor : {1, 2, 4}) {
    SCOPED_TRACE("divisor " + std::to_string(divisor));
    ui::SceneView view;
    ASSERT_TRUE(view.draw(in, {}, scene, live::ScenePlan{true, divisor}));
    const glm::vec4 expected = glm::vec4(40.0f, 24.0f, -12.0f, -8.0f) / float(divisor);
    const auto texels = shownTexels(view, 64 / divisor, 48 / divisor);
    const auto wrong = std::count_if(texels.begin(), texels.end(), [&](glm::vec4 t) { return t != expected; });
    EXPECT_EQ(wrong, 0) << "of " << texels.size() << " texels; the first is " << rgba(texels[0]) << ", not "
                        << rgba(expected);
  }
}

// The contract's User rows are set once a draw: by the hook (the uniform
// table) when there is one, which finds them untouched, else from the
// scene parameters.
TEST_F(ShaderInputs, UserRowsAreSetByTheHookOrFromTheParamsNotBoth) {
  auto program = build(R"(#version 330 core
uniform vec3 materialDiffuse;
uniform float shininess;
uniform vec2 resolution;
out vec4 colour;
void main() { colour = vec4(materialDiffuse, shininess + resolution.x); }
)");
  ASSERT_TRUE(program);
  auto read = [&](const char* name) {
    std::array<float, 3> v{-1.0f, -1.0f, -1.0f};
    glGetUniformfv(program->id(), program->uniformLocation(name), v.data());
    return v;
  };
  auto target = render::RenderTarget::create(4, 4, 0);
  ASSERT_TRUE(target) << target.error();
  params_.material.diffuse = {0.25f, 0.5f, 0.75f};
  params_.material.shininess = 7.0f;

  std::array<float, 3> seenByHook{};
  float resolutionInHook = 0.0f;
  render::drawFrame(inputs(*program), *target, [&](const gl::Program&) {
    seenByHook = read("materialDiffuse");
    resolutionInHook = read("resolution")[0];
  });
  EXPECT_EQ(seenByHook, (std::array<float, 3>{0.0f, 0.0f, 0.0f})) << "the renderer set what the hook sets";
  EXPECT_EQ(resolutionInHook, 4.0f) << "the program's own rows come first";

  render::drawFrame(inputs(*program), *target);
  EXPECT_EQ(read("materialDiffuse"), (std::array<float, 3>{0.25f, 0.5f, 0.75f}));
  EXPECT_EQ(read("shininess")[0], 7.0f);
}

// A sequence from the command line: frame i is drawn with frame = i.
TEST_F(ShaderInputs, InASequenceFrameIsTheFramesIndex) {
  const fs::path dir = fs::temp_directory_path() / ("ps_shader_inputs_seq_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_TRUE(fs::create_directories(dir));
  ASSERT_NO_FATAL_FAILURE(writeText(dir / "inputs.vert", kFullScreenVertex));
  ASSERT_NO_FATAL_FAILURE(writeText(dir / "inputs.frag", kResolutionAndFrame));
  ASSERT_TRUE(io::writeImage(dir / "normal.png", test::solidImage(4, 4, {0.5f, 0.5f, 1.0f})));
  ASSERT_TRUE(io::writeImage(dir / "probe.png", test::solidImage(4, 4, {0.0f, 0.0f, 0.0f})));
  const auto run = test::runProgram({"render", (dir / "inputs.vert").string(), (dir / "inputs.frag").string(),
                                     (dir / "probe.png").string(), (dir / "normal.png").string(), "--size", "8x6",
                                     "--frames", "4", "--out", (dir / "f_%02d.exr").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    char name[32];
    std::snprintf(name, sizeof name, "f_%02d.exr", i);
    auto image = io::loadImage(dir / name);
    ASSERT_TRUE(image) << image.error();
    const glm::dvec4 p = uniformPixel(*image);
    EXPECT_EQ(p.x, 8.0);
    EXPECT_EQ(p.y, 6.0);
    EXPECT_EQ(p.z, double(i));
  }
  fs::remove_all(dir);
}

// gl::Program's typed setters, read back with glGetUniform*.
TEST_F(ShaderInputs, ProgramTypedSettersSetWhatGlReadsBack) {
  auto program = build(R"(#version 330 core
uniform float f;
uniform vec3 v3;
uniform ivec2 i2;
uniform uvec4 u4;
uniform bool b;
uniform mat2x3 m23;
uniform mat4 m4;
uniform vec2 arr[3];
out vec4 colour;
void main() {
  colour = vec4(f + v3.z + float(i2.y) + float(u4.w) + (b ? 1.0 : 0.0) + m23[1][2] + m4[3][3] + arr[2].y);
}
)");
  ASSERT_TRUE(program);
  const gl::Program& p = *program;
  p.use();
  const std::array<float, 1> f{1.5f};
  const std::array<float, 3> v3{1.0f, 2.0f, 3.0f};
  const std::array<GLint, 2> i2{-4, 5};
  const std::array<GLuint, 4> u4{1u, 2u, 3u, 4000000000u};
  const std::array<GLint, 1> b{1};
  const std::array<float, 6> m23{1, 2, 3, 4, 5, 6};  // 2 columns of 3
  std::array<float, 16> m4{};
  for (int i = 0; i < 16; ++i) m4[std::size_t(i)] = float(i) * 0.5f;
  const std::array<float, 6> arr{1, 2, 3, 4, 5, 6};  // three vec2 at once
  p.setFloats(p.uniformLocation("f"), 1, f);
  p.setFloats(p.uniformLocation("v3"), 3, v3);
  p.setInts(p.uniformLocation("i2"), 2, i2);
  p.setUints(p.uniformLocation("u4"), 4, u4);
  p.setInts(p.uniformLocation("b"), 1, b);
  p.setMatrices(p.uniformLocation("m23"), 2, 3, m23);
  p.setMatrices(p.uniformLocation("m4"), 4, 4, m4);
  p.setFloats(p.uniformLocation("arr"), 2, arr);
  p.setFloats(-1, 3, v3);  // a uniform the program lacks: skipped
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  auto floats = [&](const char* name, std::size_t n) {
    std::vector<float> out(16, -99.0f);
    glGetUniformfv(p.id(), p.uniformLocation(name), out.data());
    out.resize(n);
    return out;
  };
  EXPECT_EQ(floats("f", 1), std::vector<float>(f.begin(), f.end()));
  EXPECT_EQ(floats("v3", 3), std::vector<float>(v3.begin(), v3.end()));
  EXPECT_EQ(floats("m23", 6), std::vector<float>(m23.begin(), m23.end()));
  EXPECT_EQ(floats("m4", 16), std::vector<float>(m4.begin(), m4.end()));
  EXPECT_EQ(floats("arr[0]", 2), (std::vector<float>{1, 2}));
  EXPECT_EQ(floats("arr[2]", 2), (std::vector<float>{5, 6}));
  std::array<GLint, 2> gotI2{};
  glGetUniformiv(p.id(), p.uniformLocation("i2"), gotI2.data());
  EXPECT_EQ(gotI2, i2);
  std::array<GLuint, 4> gotU4{};
  glGetUniformuiv(p.id(), p.uniformLocation("u4"), gotU4.data());
  EXPECT_EQ(gotU4, u4);
  GLint gotB = 0;
  glGetUniformiv(p.id(), p.uniformLocation("b"), &gotB);
  EXPECT_EQ(gotB, 1);
  glUseProgram(0);
}

}  // namespace
