// A shader's own sampler2D uniforms sample the image in their texture slot
// (live/user_textures.h) exactly as a CPU evaluation of OpenGL's sampling
// says: a full-screen quad reads the texture at uv = gl_FragCoord.xy /
// resolution * scale + offset, and every pixel is compared with the texel
// (nearest) or the blend of texels (linear) the CPU picks.
//
//  - four coloured texels land in the right quadrants: (0,0) is the image's
//    bottom-left corner;
//  - nearest against linear across a black-white edge;
//  - mipmap against linear where a fine checkerboard is drawn small;
//  - repeat, clamp and mirror at uv from -1 to 2;
//  - @srgb decodes an 8-bit file, and without it the values are as stored;
//    an EXR stays float (4.0 reads as 4.0);
//  - a @texture default loads relative to the shader, a missing one is an
//    error in words and draws black; an image rewritten on disk reloads in
//    place through the LiveReloader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "render/user_texture.h"
#include "watch/file_watcher.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

constexpr int kSize = 48;
// The RGBA16F target and half-float texels: 1e-3 for values up to ~2.
constexpr double kExact = 2e-3;
// llvmpipe blends texels with 8-bit fixed-point weights.
constexpr double kBlend = 1.0 / 128.0;

std::string shaderText(const std::string& annotations, double scale, double offset) {
  return "#version 330 core\nuniform vec2 resolution;\nuniform sampler2D tex; // " + annotations +
         "\nout vec4 fragColor;\nvoid main() {\n  vec2 uv = gl_FragCoord.xy / resolution * " + std::to_string(scale) +
         " + " + std::to_string(offset) + ";\n  fragColor = vec4(texture(tex, uv).rgb, 1.0);\n}\n";
}

// Top row first, as files hold them: red, green over blue, white.
ps::Image fourTexels() {
  ps::Image image(2, 2, 3);
  const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) std::copy_n(colours[i], 3, image.at(i % 2, i / 2));
  return image;
}

// The texel index GL's nearest filter takes for coordinate u over n texels.
int nearestIndex(double u, int n, TextureWrap wrap) {
  double w = u;
  if (wrap == TextureWrap::Repeat) w = u - std::floor(u);
  if (wrap == TextureWrap::Mirror) {
    const double m = u - 2.0 * std::floor(u / 2.0);
    w = m < 1.0 ? m : 2.0 - m;
  }
  return std::clamp(int(std::floor(w * n)), 0, n - 1);
}

// How far u is from a texel boundary, in texels: pixels that close are
// left out, where GPU rounding may pick either texel.
double boundaryDistance(double u, int n) {
  const double t = u * n;
  return std::abs(t - std::round(t));
}

class UserTextures : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("ps_user_textures_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
    files_ = {dir_ / "quad.vert", dir_ / "tex.frag", dir_ / "probe.png", dir_ / "normal.png"};
    std::ofstream(files_.vertex) << test::kFullScreenVertex;
    ASSERT_TRUE(io::writeImage(files_.lightProbe, test::solidImage(2, 2, {0.5f, 0.5f, 0.5f})));
    ASSERT_TRUE(io::writeImage(files_.normalMap, test::solidImage(2, 2, {0.5f, 0.5f, 1.0f})));
  }
  void TearDown() override {
    reloader_.reset();
    watcher_.reset();
    session_.reset();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  void start(const std::string& fragment) {
    std::ofstream(files_.fragment) << fragment;
    auto loaded = live::SceneSession::load({files_, 1}, io::loadImage);
    ASSERT_TRUE(loaded) << loaded.error();
    session_.emplace(std::move(*loaded));
    ASSERT_TRUE(session_->shaders().history().back().ok) << session_->shaders().lastOutcome().report();
  }
  void bind(const ps::Image& image, const std::string& name = "tex.png") {
    ASSERT_TRUE(io::writeImage(dir_ / name, image));
    auto bound = session_->bindUserTexture("tex", dir_ / name);
    ASSERT_TRUE(bound) << bound.error();
  }
  ps::Image render() {
    return test::renderFrame(session_->shaders().program(), session_->mesh(MeshKind::Plane), camera_, params_,
                             session_->textures(), kSize, kSize);
  }
  // uv at the centre of output pixel (x, row), rows from the top.
  static glm::dvec2 uvAt(int x, int row, double scale, double offset) {
    return {(x + 0.5) / kSize * scale + offset, (kSize - row - 0.5) / kSize * scale + offset};
  }

  fs::path dir_;
  live::SceneFiles files_;
  std::optional<live::SceneSession> session_;
  std::unique_ptr<live::FileWatcher> watcher_;
  std::unique_ptr<live::LiveReloader> reloader_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
};

TEST_F(UserTextures, FourTexelsLandInTheirQuadrantsWithTheOriginBottomLeft) {
  start(shaderText("@filter(nearest)", 1.0, 0.0));
  if (HasFatalFailure()) return;
  bind(fourTexels());
  const ps::Image out = render();
  ASSERT_EQ(out.width, kSize);
  const struct {
    int x, row;
    glm::dvec3 rgb;
    const char* where;
  } quadrants[] = {{8, 8, {1, 0, 0}, "top left"},
                   {40, 8, {0, 1, 0}, "top right"},
                   {8, 40, {0, 0, 1}, "bottom left"},
                   {40, 40, {1, 1, 1}, "bottom right"}};
  for (const auto& q : quadrants) {
    const glm::dvec4 p = test::pixel(out, q.x, q.row);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], q.rgb[c], kExact) << q.where << ", channel " << c;
  }
}

TEST_F(UserTextures, EveryWrapModeMatchesTheCpuOutsideZeroToOne) {
  const ps::Image image = fourTexels();
  for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror}) {
    SCOPED_TRACE(std::string(textureWrapName(wrap)));
    session_.reset();
    start(shaderText("@filter(nearest) @wrap(" + std::string(textureWrapName(wrap)) + ")", 3.0, -1.0));
    if (HasFatalFailure()) return;
    bind(image);
    const ps::Image out = render();
    ASSERT_EQ(out.width, kSize);
    int compared = 0, wrong = 0;
    for (int row = 0; row < kSize; ++row) {
      for (int x = 0; x < kSize; ++x) {
        const glm::dvec2 uv = uvAt(x, row, 3.0, -1.0);
        if (boundaryDistance(uv.x, 2) < 0.05 || boundaryDistance(uv.y, 2) < 0.05) continue;
        const int i = nearestIndex(uv.x, 2, wrap);
        const int j = nearestIndex(uv.y, 2, wrap);  // from the bottom
        const float* texel = image.at(i, image.height - 1 - j);
        const glm::dvec4 p = test::pixel(out, x, row);
        ++compared;
        bool same = true;
        for (int c = 0; c < 3; ++c) same = same && std::abs(p[c] - texel[c]) < kExact;
        if (!same && wrong++ < 3) ADD_FAILURE() << "pixel " << x << "," << row << " at uv " << uv.x << "," << uv.y;
      }
    }
    EXPECT_GT(compared, kSize * kSize / 2);
    EXPECT_EQ(wrong, 0);
  }
}

TEST_F(UserTextures, LinearBlendsAcrossAnEdgeAndNearestDoesNot) {
  ps::Image edge(2, 1, 1);
  edge.pixels = {0.0f, 1.0f};
  double largestStep[2] = {0, 0};
  for (int linear = 0; linear < 2; ++linear) {
    session_.reset();
    start(shaderText(linear ? "@filter(linear) @wrap(clamp)" : "@filter(nearest) @wrap(clamp)", 1.0, 0.0));
    if (HasFatalFailure()) return;
    bind(edge);
    const ps::Image out = render();
    ASSERT_EQ(out.width, kSize);
    for (int x = 0; x < kSize; ++x) {
      const double u = uvAt(x, 0, 1.0, 0.0).x;
      // GL's bilinear filter over two texels, clamped at the edges.
      const double s = std::clamp(u * 2.0 - 0.5, 0.0, 1.0);
      const double expected = linear ? s : (u < 0.5 ? 0.0 : 1.0);
      EXPECT_NEAR(test::pixel(out, x, 10).r, expected, linear ? kBlend : kExact) << "x " << x << (linear ? " linear" : " nearest");
      if (x > 0) largestStep[linear] = std::max(largestStep[linear], test::pixel(out, x, 10).r - test::pixel(out, x - 1, 10).r);
    }
  }
  EXPECT_GT(largestStep[0], 0.99) << "nearest jumps from black to white";
  EXPECT_LT(largestStep[1], 0.1) << "linear ramps";
}

// Black and white texels alternating, one texel each.
ps::Image checkerboard(int n) {
  ps::Image image(n, n, 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) *image.at(x, y) = float((x + y) % 2);
  return image;
}

// Five texels a pixel, an odd number, so each pixel's centre falls on a
// texel's centre: linear reads that one texel, black or white. Every mip
// level below the first is the checkerboard's mean, 0.5, and at five texels
// a pixel trilinear filtering reads levels 2 and 3.
TEST_F(UserTextures, MipmapAveragesAFineCheckerboardWhereLinearAliases) {
  constexpr int kTexelsPerPixel = 5;
  const ps::Image image = checkerboard(kSize * kTexelsPerPixel);
  for (const bool mipmap : {true, false}) {
    SCOPED_TRACE(mipmap ? "mipmap" : "linear");
    session_.reset();
    start(shaderText(mipmap ? "@filter(mipmap)" : "@filter(linear)", 1.0, 0.0));
    if (HasFatalFailure()) return;
    bind(image);
    const ps::Image out = render();
    ASSERT_EQ(out.width, kSize);
    int wrong = 0;
    for (int row = 0; row < kSize; ++row) {
      for (int x = 0; x < kSize; ++x) {
        const int i = x * kTexelsPerPixel + kTexelsPerPixel / 2;
        const int j = (kSize - 1 - row) * kTexelsPerPixel + kTexelsPerPixel / 2;  // from the bottom
        const double expected = mipmap ? 0.5 : *image.at(i, image.height - 1 - j);
        const double got = test::pixel(out, x, row).r;
        if (std::abs(got - expected) > kBlend && wrong++ < 3)
          ADD_FAILURE() << "pixel " << x << "," << row << " is " << got << ", not " << expected;
      }
    }
    EXPECT_EQ(wrong, 0);
  }
}

TEST_F(UserTextures, SrgbDecodesAnEightBitFileAndFloatsStayFloat) {
  const ps::Image grey = test::solidImage(1, 1, {128.0f / 255.0f, 64.0f / 255.0f, 1.0f});
  for (bool srgb : {false, true}) {
    session_.reset();
    start(shaderText(srgb ? "@srgb" : "@filter(linear)", 1.0, 0.0));
    if (HasFatalFailure()) return;
    bind(grey);
    const glm::dvec4 p = test::pixel(render(), kSize / 2, kSize / 2);
    const double r = srgb ? ps::srgbToLinear(128.0f / 255.0f) : 128.0 / 255.0;
    const double g = srgb ? ps::srgbToLinear(64.0f / 255.0f) : 64.0 / 255.0;
    EXPECT_NEAR(p.r, r, kExact) << (srgb ? "@srgb" : "as stored");
    EXPECT_NEAR(p.g, g, kExact) << (srgb ? "@srgb" : "as stored");
    EXPECT_NEAR(p.b, 1.0, kExact);
  }
  ps::Image hdr(1, 1, 3);
  hdr.pixels = {4.0f, 0.25f, 16.0f};
  bind(hdr, "bright.exr");  // @srgb still on: a float file ignores it
  const glm::dvec4 p = test::pixel(render(), kSize / 2, kSize / 2);
  EXPECT_NEAR(p.r, 4.0, 1e-2);
  EXPECT_NEAR(p.g, 0.25, 1e-3);
  EXPECT_NEAR(p.b, 16.0, 2e-2);
  EXPECT_TRUE(session_->userTextures().find("tex")->floats);
}

TEST_F(UserTextures, TheDefaultLoadsBesideTheShaderAndAMissingOneSaysSo) {
  fs::create_directories(dir_ / "img");
  ASSERT_TRUE(io::writeImage(dir_ / "img" / "four.png", fourTexels()));
  start(shaderText("@texture(\"img/four.png\") @filter(nearest)", 1.0, 0.0));
  if (HasFatalFailure()) return;
  EXPECT_TRUE(session_->userTextureErrors().empty());
  EXPECT_NEAR(test::pixel(render(), 8, 40).b, 1.0, kExact) << "bottom left is the blue texel";

  session_.reset();
  start(shaderText("@texture(\"img/none.png\")", 1.0, 0.0));
  if (HasFatalFailure()) return;
  const auto errors = session_->userTextureErrors();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("tex: cannot read " + (dir_ / "img" / "none.png").string()), std::string::npos) << errors[0];
  const glm::dvec4 p = test::pixel(render(), 20, 20);
  EXPECT_NEAR(p.r + p.g + p.b, 0.0, kExact) << "a slot without an image reads black";
  EXPECT_FALSE(session_->bindUserTexture("resolution", dir_ / "img" / "four.png"));
  EXPECT_EQ(session_->bindUserTexture("nope", dir_ / "img" / "four.png").error(), "no uniform named 'nope' in this shader");
}

TEST_F(UserTextures, AnImageRewrittenOnDiskReloadsInPlace) {
  start(shaderText("@filter(nearest)", 1.0, 0.0));
  if (HasFatalFailure()) return;
  bind(fourTexels());
  watcher_ = std::make_unique<live::FileWatcher>(live::WatcherOptions{});
  reloader_ = std::make_unique<live::LiveReloader>(*session_, *watcher_);
  EXPECT_NEAR(test::pixel(render(), 8, 8).r, 1.0, kExact);
  ASSERT_TRUE(io::writeImage(dir_ / "tex.png", test::solidImage(2, 2, {0.0f, 1.0f, 1.0f})));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  bool reloaded = false;
  while (!reloaded && std::chrono::steady_clock::now() < deadline) {
    const live::ReloadStep step = reloader_->poll();
    reloaded = !step.texturesReloaded.empty();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(reloaded) << "the rewritten image was not reloaded within 3 s";
  const glm::dvec4 p = test::pixel(render(), 8, 8);
  EXPECT_NEAR(p.r, 0.0, kExact);
  EXPECT_NEAR(p.g, 1.0, kExact);
}

}  // namespace
