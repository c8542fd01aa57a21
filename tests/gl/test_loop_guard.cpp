// The loop guard compiled and run (shader/loop_guard.h): endless loops end
// at the guard, the code after them runs, and the program says which loops
// it stopped; a shader whose loops end draws the same pixels with the guard
// as without; the compiler's messages keep the user's lines and columns.
//
// llvmpipe bounds a loop's run time by itself, and what makes many endless
// loops in a row slow there is the compile (16 of them: 22 s unguarded, 5 s
// guarded; README.md, Reliability), which no rewrite of the source bounds. So these
// tests check what the guard does, not how long a frame takes.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <string>

#include "gl_fixture.h"
#include "live/shader_session.h"
#include "render/plane.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using test::GlTest;

using test::kFullScreenVertex;

// `zero` is 0 at run time, which the compiler cannot know: each loop steps
// by nothing and never ends.
std::string endlessLoops(int loops) {
  std::string s = "#version 330 core\nuniform int zero;\nout vec4 colour;\nvoid main() {\n  int n = 0;\n";
  for (int i = 0; i < loops; ++i) s += "  for (int i = 0; i >= zero; i += zero) n += 1;\n";
  return s + "  colour = vec4(0.25, 0.5, float(n > 0), 1.0);\n}\n";
}

constexpr const char* kEndingLoops = R"(#version 330 core
uniform vec2 resolution;
out vec4 colour;
void main() {
    vec2 p = gl_FragCoord.xy / resolution;
    float s = 0.0;
    for (int i = 0; i < 12; ++i) {
        int j = 0;
        while (j < i) { s += p.x * 0.01; ++j; }
    }
    do { s *= 0.9; } while (s > 1.0);
    for (int k = 0; k < 3; ++k) if (p.x > 0.5) s += 0.1; else s -= 0.05;
    while (s < 0.0) if (p.y > 0.5) s += 0.2; else s += 0.1;
    for (int k = 0; k < 2; ++k) if (p.y > 0.7) s += 0.01; else if (p.y < 0.3) s -= 0.01;
        else for (int m = 0; m < 2; ++m) if (p.x > 0.5) s += 0.02; else s += 0.03;
    do if (s > 2.0) s -= 1.0; else s += 0.01; while (s > 2.0);
    colour = vec4(s, p.y, 0.5, 1.0);
}
)";
// kEndingLoops' loops, five of them with one if ... else statement as their body.
constexpr std::size_t kEndingLoopCount = 8;

class LoopGuardTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    dir_ = fs::temp_directory_path() / ("ps_loop_guard_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write("quad.vert", kFullScreenVertex);
    plane_.emplace(render::GpuMesh::upload(render::makePlane(1)));
    textures_.normalMap = test::flatNormalMap();
    textures_.lightProbe = render::solidTexture(1, 1, 1, 1);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  // A session on quad.vert + `fragment`, built as an edit would build it.
  live::ShaderSession session(const std::string& fragment, int maxIterations, bool guard = true) {
    write("shader.frag", fragment);
    live::ShaderSession s({dir_ / "quad.vert", dir_ / "shader.frag"});
    if (guard) {
      live::LoopGuardOptions o;
      o.maxIterations = maxIterations;
      s.setLoopGuardForEdits(o);
    }
    s.reload("test", live::Clock::now(), live::BuildCause::Edit);
    return s;
  }

  ps::Image draw(live::ShaderSession& s, int width, int height) {
    auto target = render::RenderTarget::create(width, height, 0);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    render::FrameInputs in{s.program(), *plane_, camera_, params_, textures_};
    render::drawFrame(in, *target, [&](const gl::Program& p) { s.uniforms().apply(p); });
    return target->readPixels();
  }

  fs::path dir_;
  std::optional<render::GpuMesh> plane_;  // made in SetUp, once there is a context
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
  render::SceneTextures textures_;
};

TEST_F(LoopGuardTest, EndlessLoopsStopAtTheGuardAndAreNamed) {
  if (!live::loopGuardCanReport()) GTEST_SKIP() << "this context has no shader storage buffers to report with";
  auto s = session(endlessLoops(4), 4096);
  ASSERT_EQ(s.state(), live::ProgramState::Good) << s.lastOutcome().report();
  ASSERT_TRUE(s.loopGuardOn());
  ASSERT_EQ(s.lastOutcome().guardedLoops.size(), 4u);
  const ps::Image image = draw(s, 16, 16);
  ASSERT_FALSE(image.empty());
  // The code after the loops ran: the guard broke out, it did not kill the
  // invocation.
  const glm::dvec4 p = test::pixel(image, 8, 8);
  EXPECT_NEAR(p.r, 0.25, 1e-3);
  EXPECT_NEAR(p.b, 1.0, 1e-3);
  const auto reports = s.takeLoopGuardReports();
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports[0], "the loop guard stopped the loop at " + (dir_ / "shader.frag").string() +
                            ":6 in 256 invocations, after 4096 iterations of all loops together; what is drawn "
                            "there is cut short");
  // Read once: the next call has nothing new.
  EXPECT_TRUE(s.takeLoopGuardReports().empty());
  // The Log's rows: one warning at each loop that fired, once.
  int warnings = 0;
  for (const auto& d : s.lastOutcome().diagnostics) {
    if (d.severity != live::Severity::Warning) continue;
    ++warnings;
    EXPECT_EQ(d.file, (dir_ / "shader.frag").string());
    EXPECT_GE(d.line, 6);
    EXPECT_LE(d.line, 9);
    EXPECT_NE(d.message.find("the loop guard stopped this loop"), std::string::npos) << d.message;
  }
  EXPECT_EQ(warnings, 4);
}

TEST_F(LoopGuardTest, LoopsThatEndDrawTheSamePixelsGuardedOrNot) {
  auto guarded = session(kEndingLoops, 65536);
  ASSERT_EQ(guarded.state(), live::ProgramState::Good) << guarded.lastOutcome().report();
  // A guarded text that does not compile falls back to the unguarded one,
  // which would draw the same pixels: the count of loops guarded tells.
  EXPECT_EQ(guarded.lastOutcome().guardedLoops.size(), kEndingLoopCount) << guarded.lastOutcome().report();
  EXPECT_TRUE(guarded.lastOutcome().guardNotes.empty()) << guarded.lastOutcome().guardNotes.front();
  auto plain = session(kEndingLoops, 65536, false);
  ASSERT_EQ(plain.state(), live::ProgramState::Good);
  EXPECT_FALSE(plain.loopGuardOn());
  const ps::Image a = draw(guarded, 64, 48), b = draw(plain, 64, 48);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_TRUE(guarded.takeLoopGuardReports().empty()) << "no loop reached the guard";
}

// A message on a line that holds guards points where the user's text is.
TEST_F(LoopGuardTest, DiagnosticsKeepTheUsersLinesAndColumns) {
  const std::string frag =
      "#version 330 core\nout vec4 colour;\nvoid main() {\n"
      "  float s; for (int i = 0; i < 3; ++i) { s += 1.0; } float t = s + u;\n"
      "  colour = vec4(t);\n}\n";
  auto guarded = session(frag, 65536);
  auto plain = session(frag, 65536, false);
  const auto& g = guarded.lastOutcome().diagnostics;
  const auto& p = plain.lastOutcome().diagnostics;
  ASSERT_FALSE(p.empty());
  ASSERT_EQ(g.size(), p.size()) << guarded.lastOutcome().report() << "\nvs\n" << plain.lastOutcome().report();
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g[i].line, p[i].line) << g[i].message;
    EXPECT_EQ(g[i].column, p[i].column) << g[i].message;
    EXPECT_EQ(g[i].message, p[i].message);
  }
}

// A warning (no error) comes from the guarded build itself: its column must
// be moved back past the guard inserted before it on the line.
TEST_F(LoopGuardTest, WarningsOfTheGuardedBuildPointAtTheUsersColumn) {
  const std::string frag =
      "#version 330 core\nout vec4 colour;\nvoid main() {\n"
      "  float s = 0.0; for (int i = 0; i < 3; ++i) { s += 1.0; } float t; colour = vec4(s + t);\n}\n";
  auto guarded = session(frag, 65536);
  auto plain = session(frag, 65536, false);
  ASSERT_TRUE(guarded.loopGuardOn()) << guarded.lastOutcome().report();
  const auto& g = guarded.lastOutcome().diagnostics;
  const auto& p = plain.lastOutcome().diagnostics;
  if (p.empty()) GTEST_SKIP() << "this driver gives no warning for an uninitialised variable";
  ASSERT_EQ(g.size(), p.size()) << guarded.lastOutcome().report();
  EXPECT_EQ(g[0].line, p[0].line);
  EXPECT_EQ(g[0].column, p[0].column) << g[0].message << "\n" << guarded.lastOutcome().rawLog << plain.lastOutcome().rawLog;
  EXPECT_GT(p[0].column, 40) << "the message should lie after the guarded loop on its line";
}

TEST_F(LoopGuardTest, AnOpeningBuildIsNotGuarded) {
  write("shader.frag", endlessLoops(1));
  live::ShaderSession s({dir_ / "quad.vert", dir_ / "shader.frag"});
  s.setLoopGuardForEdits(live::LoopGuardOptions{});
  s.reload("start");
  EXPECT_FALSE(s.loopGuardOn());
  EXPECT_TRUE(s.lastOutcome().guardedLoops.empty());
}

}  // namespace
