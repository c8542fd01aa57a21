// Live reload end to end, headless: real files in a fresh temp directory, the
// real FileWatcher (inotify) and LiveReloader, and frames drawn on EGL and
// read back. Each step saves a file, pumps the reloader as the window's frame
// loop does (poll until it reports what the step waits for, 3 s deadline),
// draws, and looks at the pixels:
// - a solid-colour shader changes colour after an atomic save and after an
//   in-place save;
// - a syntax error keeps the old picture and reports the file and line; the
//   fix shows the new one;
// - a shader that never compiled draws the built-in fallback's stripes;
// - editing an #include'd file rebuilds;
// - a rewritten normal map reloads in place; a corrupt one keeps the old
//   texture and reports why.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "watch/atomic_write.h"
#include "watch/file_watcher.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "render/camera.h"
#include "render/scene_params.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using namespace ps;
using live::ProgramState;
using live::ReloadStep;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr auto kDeadline = 3s;

const glm::dvec3 kRed{1, 0, 0};
const glm::dvec3 kGreen{0, 1, 0};
const glm::dvec3 kBlue{0, 0, 1};
const glm::dvec3 kMagenta{1, 0, 1};
const glm::dvec3 kBlack{0, 0, 0};

const char* const kVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 2) in vec2 uv;
uniform mat4 mvp;
out vec2 vUv;
void main() {
    vUv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
)glsl";

std::string solidFragment(const std::string& rgb) {
  return "#version 330 core\nout vec4 fragColor;\nvoid main() {\n    fragColor = vec4(" + rgb + ", 1.0);\n}\n";
}

// A syntax error on line 4: an operator with nothing after it.
const char* const kBrokenFragment =
    "#version 330 core\n"
    "out vec4 fragColor;\n"
    "void main() {\n"
    "    fragColor = vec4(1.0, 1.0, 0.0, 1.0) + ;\n"
    "}\n";
constexpr int kBrokenLine = 4;

// Shows the normal map's texel: what the texture test looks at.
const char* const kNormalMapFragment = R"glsl(#version 330 core
in vec2 vUv;
uniform sampler2D normalMap;
out vec4 fragColor;
void main() { fragColor = vec4(texture(normalMap, vUv).rgb, 1.0); }
)glsl";

enum class SaveMethod { AtomicRename, InPlace };

void saveFile(const fs::path& path, const std::string& text, SaveMethod method) {
  if (method == SaveMethod::AtomicRename) {
    auto saved = live::writeFileAtomically(path, text);
    ASSERT_TRUE(saved.ok()) << saved.error();
  } else {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    ASSERT_TRUE(out.good()) << "cannot write " << path;
  }
}

std::string describeColour(glm::dvec4 p) {
  return "(" + std::to_string(p.r) + ", " + std::to_string(p.g) + ", " + std::to_string(p.b) + ")";
}

bool near(glm::dvec4 p, glm::dvec3 rgb) {
  return std::abs(p.r - rgb.r) < 0.02 && std::abs(p.g - rgb.g) < 0.02 && std::abs(p.b - rgb.b) < 0.02;
}

class LiveReload : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("ps_live_reload_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
    files_ = {dir_ / "scene.vert", dir_ / "scene.frag", dir_ / "probe.png", dir_ / "normalmap.png"};
    writeText(files_.vertex, kVertex);
    writeImage(files_.lightProbe, {0.5f, 0.5f, 0.5f});
    writeImage(files_.normalMap, {0.5f, 0.5f, 1.0f});
  }

  void TearDown() override {
    reloader_.reset();
    watcher_.reset();
    session_.reset();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  static void writeText(const fs::path& path, const std::string& text) {
    saveFile(path, text, SaveMethod::InPlace);
  }

  static void writeImage(const fs::path& path, glm::vec3 rgb) {
    auto written = io::writeImage(path, test::solidImage(4, 4, rgb));
    ASSERT_TRUE(written.ok()) << written.error();
  }

  // Loads the scene from files_ and starts watching, as the window does.
  void start() {
    auto loaded = live::SceneSession::load({files_, 8}, io::loadImage);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    session_.emplace(std::move(*loaded));
    watcher_ = std::make_unique<live::FileWatcher>(live::WatcherOptions{});
    reloader_ = std::make_unique<live::LiveReloader>(*session_, *watcher_);
  }

  live::ShaderSession& shaders() { return session_->shaders(); }

  // The frame loop: poll until `done` says the step came, or the deadline.
  // Returns the step that satisfied it, or an empty one (with a failure).
  ReloadStep pumpUntil(const std::function<bool(const ReloadStep&)>& done, const std::string& what) {
    const auto end = Clock::now() + kDeadline;
    while (Clock::now() < end) {
      ReloadStep step = reloader_->poll();
      if (done(step)) return step;
      std::this_thread::sleep_for(5ms);
    }
    ADD_FAILURE() << "no " << what << " within 3 s";
    return {};
  }

  ReloadStep pumpUntilRebuilt() {
    return pumpUntil([](const ReloadStep& s) { return s.shadersRebuilt; }, "shader rebuild");
  }

  ps::Image render() {
    ps::Image image = test::renderFrame(shaders().program(), session_->mesh(live::MeshKind::Plane), camera_,
                                            params_, session_->textures(), kWidth, kHeight);
    shaders().markPresented();
    return image;
  }

  // A pixel well inside the plane (the image centre, checked to be inside).
  glm::dvec4 planePixel(const ps::Image& image) {
    const test::ProjectedQuad quad(camera_, kWidth, kHeight);
    const int x = kWidth / 2, y = kHeight / 2;
    EXPECT_GT(quad.insideDistance({x + 0.5, y + 0.5}), 3.0) << "the image centre is not on the plane";
    if (image.width != kWidth || image.height != kHeight) {
      ADD_FAILURE() << "no image";
      return {};
    }
    return test::pixel(image, x, y);
  }

  void expectPlaneColour(glm::dvec3 rgb, const std::string& when) {
    const glm::dvec4 p = planePixel(render());
    EXPECT_TRUE(near(p, rgb)) << when << ": the plane is " << describeColour(p) << ", expected "
                              << describeColour(glm::dvec4(rgb, 1.0));
  }

  fs::path dir_;
  live::SceneFiles files_;
  std::optional<live::SceneSession> session_;
  std::unique_ptr<live::FileWatcher> watcher_;
  std::unique_ptr<live::LiveReloader> reloader_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
};

class LiveReloadSave : public LiveReload, public ::testing::WithParamInterface<SaveMethod> {};

TEST_P(LiveReloadSave, NewColourThenErrorKeepsTheOldPictureThenTheFixShows) {
  const SaveMethod method = GetParam();
  writeText(files_.fragment, solidFragment("1.0, 0.0, 0.0"));
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_EQ(shaders().state(), ProgramState::Good) << shaders().lastOutcome().report();
  expectPlaneColour(kRed, "at start");

  saveFile(files_.fragment, solidFragment("0.0, 1.0, 0.0"), method);
  const ReloadStep changed = pumpUntilRebuilt();
  ASSERT_TRUE(changed.shadersRebuilt);
  EXPECT_EQ(shaders().state(), ProgramState::Good) << shaders().lastOutcome().report();
  EXPECT_EQ(changed.changedFiles, std::vector<fs::path>{files_.fragment});
  expectPlaneColour(kGreen, "after the change");
  // The frame was marked presented: the reload has a latency, from the file
  // event, that includes its compile time.
  ASSERT_TRUE(shaders().history().back().latencyMs.has_value());
  EXPECT_GE(*shaders().history().back().latencyMs, shaders().history().back().compileLinkMs);
  EXPECT_EQ(shaders().history().back().trigger, files_.fragment.string());

  saveFile(files_.fragment, kBrokenFragment, method);
  ASSERT_TRUE(pumpUntilRebuilt().shadersRebuilt);
  EXPECT_EQ(shaders().state(), ProgramState::StaleAfterError);
  EXPECT_FALSE(shaders().history().back().ok);
  EXPECT_GE(shaders().errorsIn(files_.fragment), 1) << shaders().lastOutcome().report();
  const auto& diagnostics = shaders().lastOutcome().diagnostics;
  const bool located = std::any_of(diagnostics.begin(), diagnostics.end(), [&](const live::Diagnostic& d) {
    return d.severity == live::Severity::Error && d.file == files_.fragment.string() && d.line == kBrokenLine;
  });
  EXPECT_TRUE(located) << "no error at " << files_.fragment.string() << ":" << kBrokenLine << " in:\n"
                       << shaders().lastOutcome().report();
  expectPlaneColour(kGreen, "after the syntax error (the last good program stays)");

  saveFile(files_.fragment, solidFragment("0.0, 0.0, 1.0"), method);
  ASSERT_TRUE(pumpUntilRebuilt().shadersRebuilt);
  EXPECT_EQ(shaders().state(), ProgramState::Good) << shaders().lastOutcome().report();
  EXPECT_EQ(shaders().errorsIn(files_.fragment), 0);
  expectPlaneColour(kBlue, "after the fix");
}

INSTANTIATE_TEST_SUITE_P(LiveReload, LiveReloadSave, ::testing::Values(SaveMethod::AtomicRename, SaveMethod::InPlace),
                         [](const ::testing::TestParamInfo<SaveMethod>& info) {
                           return info.param == SaveMethod::AtomicRename ? std::string("AtomicRename")
                                                                         : std::string("InPlace");
                         });

TEST_F(LiveReload, NeverCompiledShaderDrawsTheFallbackStripesUntilFixed) {
  writeText(files_.fragment, kBrokenFragment);
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_EQ(shaders().state(), ProgramState::Fallback);
  EXPECT_FALSE(shaders().history().back().ok);
  EXPECT_GE(shaders().errorsIn(files_.fragment), 1);

  // app/live/fallback_shaders.cpp: screen-space diagonal bands 16 px wide,
  // black and magenta, over the mesh; the background is cleared to black.
  const ps::Image image = render();
  ASSERT_EQ(image.width, kWidth);
  const test::ProjectedQuad quad(camera_, kWidth, kHeight);
  int magenta = 0, checked = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const glm::dvec4 p = test::pixel(image, x, y);
      // Away from the plane's edge, the band formula decides the colour;
      // gl_FragCoord has y up, image rows go down.
      if (quad.insideDistance({x + 0.5, y + 0.5}) < 1.5) continue;
      const double fx = x + 0.5, fy = (kHeight - 1 - y) + 0.5;
      const bool band = std::fmod(std::floor((fx + fy) / 16.0), 2.0) == 1.0;
      ++checked;
      if (band) ++magenta;
      ASSERT_TRUE(near(p, band ? kMagenta : kBlack))
          << "pixel (" << x << ", " << y << ") is " << describeColour(p) << ", expected the fallback's "
          << (band ? "magenta" : "black") << " band";
    }
  }
  EXPECT_GT(checked, kWidth * kHeight / 8);
  EXPECT_GT(magenta, checked / 4);

  writeText(files_.fragment, solidFragment("1.0, 0.0, 0.0"));
  ASSERT_TRUE(pumpUntilRebuilt().shadersRebuilt);
  EXPECT_EQ(shaders().state(), ProgramState::Good) << shaders().lastOutcome().report();
  expectPlaneColour(kRed, "after the first good build");
}

TEST_F(LiveReload, EditingAnIncludedFileRebuilds) {
  const fs::path include = dir_ / "lib" / "colour.glsl";
  fs::create_directories(include.parent_path());
  writeText(include, "vec3 surfaceColour() { return vec3(1.0, 0.0, 0.0); }\n");
  writeText(files_.fragment,
            "#version 330 core\n#include \"lib/colour.glsl\"\nout vec4 fragColor;\n"
            "void main() { fragColor = vec4(surfaceColour(), 1.0); }\n");
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_EQ(shaders().state(), ProgramState::Good) << shaders().lastOutcome().report();
  const auto& deps = shaders().dependencies();
  EXPECT_TRUE(std::any_of(deps.begin(), deps.end(),
                          [&](const fs::path& d) { return fs::weakly_canonical(d) == fs::weakly_canonical(include); }))
      << "the include is not among the program's dependencies";
  expectPlaneColour(kRed, "at start");

  saveFile(include, "vec3 surfaceColour() { return vec3(0.0, 1.0, 0.0); }\n", SaveMethod::AtomicRename);
  const ReloadStep step = pumpUntilRebuilt();
  ASSERT_TRUE(step.shadersRebuilt);
  EXPECT_EQ(shaders().history().back().trigger, (dir_ / "lib/colour.glsl").lexically_normal().string());
  expectPlaneColour(kGreen, "after editing the include");

  // An error in the include is reported against the include.
  saveFile(include, "vec3 surfaceColour() { return vec3(0.0, 0.0, 1.0) }\n", SaveMethod::InPlace);
  ASSERT_TRUE(pumpUntilRebuilt().shadersRebuilt);
  EXPECT_EQ(shaders().state(), ProgramState::StaleAfterError);
  EXPECT_GE(shaders().errorsIn((dir_ / "lib/colour.glsl").lexically_normal()), 1) << shaders().lastOutcome().report();
  expectPlaneColour(kGreen, "after breaking the include");
}

TEST_F(LiveReload, RewrittenNormalMapReloadsInPlaceAndACorruptOneKeepsTheOld) {
  writeImage(files_.normalMap, {0.0f, 0.0f, 1.0f});
  writeText(files_.fragment, kNormalMapFragment);
  ASSERT_NO_FATAL_FAILURE(start());
  ASSERT_EQ(shaders().state(), ProgramState::Good) << shaders().lastOutcome().report();
  expectPlaneColour(kBlue, "at start");
  const std::uint64_t builds = shaders().buildCount();

  auto reloadedNormalMap = [&](const ReloadStep& s) {
    return std::find(s.texturesReloaded.begin(), s.texturesReloaded.end(), files_.normalMap) !=
           s.texturesReloaded.end();
  };
  writeImage(files_.normalMap, {1.0f, 1.0f, 0.0f});  // io::writeImage: temp file + rename
  const ReloadStep reloaded = pumpUntil(reloadedNormalMap, "normal-map reload");
  EXPECT_TRUE(reloaded.textureErrors.empty());
  EXPECT_FALSE(reloaded.shadersRebuilt);
  EXPECT_EQ(shaders().buildCount(), builds) << "an image change rebuilt the program";
  expectPlaneColour({1, 1, 0}, "after rewriting the normal map");

  // Not an image any more: the old texture stays, and the step says why.
  {
    std::ofstream out(files_.normalMap, std::ios::binary | std::ios::trunc);
    out << "this is not a PNG file, whatever its name says\n";
  }
  const ReloadStep failed = pumpUntil([](const ReloadStep& s) { return !s.textureErrors.empty(); },
                                      "texture error");
  ASSERT_EQ(failed.textureErrors.size(), 1u);
  EXPECT_NE(failed.textureErrors[0].find(files_.normalMap.filename().string()), std::string::npos)
      << failed.textureErrors[0];
  EXPECT_TRUE(failed.texturesReloaded.empty());
  expectPlaneColour({1, 1, 0}, "after corrupting the normal map");

  // And a good image again reloads.
  writeImage(files_.normalMap, {0.0f, 1.0f, 0.0f});
  pumpUntil(reloadedNormalMap, "normal-map reload after the error");
  expectPlaneColour(kGreen, "after repairing the normal map");
}

// The OBJ file is watched like the images: a save draws the new mesh, a
// broken one keeps the last good mesh and says why with the line, and the
// fix loads again.
TEST_F(LiveReload, AnObjMeshReloadsOnSaveAndABrokenSaveKeepsTheLastGoodOne) {
  writeText(files_.fragment, solidFragment("1.0, 0.0, 0.0"));
  files_.mesh = dir_ / "shape.obj";
  const std::string square = "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  writeText(files_.mesh, square + "f 1/1 2/2 3/3\n");
  start();
  ASSERT_TRUE(session_);
  ASSERT_TRUE(session_->hasObjMesh());
  EXPECT_EQ(session_->mesh(live::MeshKind::Obj).indexCount(), 3u);
  const auto revision = session_->meshRevision();

  saveFile(files_.mesh, square + "f 1/1 2/2 3/3 4/4\n", SaveMethod::AtomicRename);
  pumpUntil([](const ReloadStep& s) { return s.meshReloaded; }, "mesh reload");
  EXPECT_EQ(session_->mesh(live::MeshKind::Obj).indexCount(), 6u);
  EXPECT_GT(session_->meshRevision(), revision);

  saveFile(files_.mesh, square + "f 1/1 2/2 9/3\n", SaveMethod::InPlace);
  const ReloadStep failed = pumpUntil([](const ReloadStep& s) { return !s.meshError.empty(); }, "mesh error");
  EXPECT_NE(failed.meshError.find("shape.obj:9: position index 9 names none of the file's 4 positions"),
            std::string::npos)
      << failed.meshError;
  EXPECT_EQ(session_->mesh(live::MeshKind::Obj).indexCount(), 6u) << "the last good mesh is not kept";

  saveFile(files_.mesh, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", SaveMethod::AtomicRename);
  const ReloadStep fixed = pumpUntil([](const ReloadStep& s) { return s.meshReloaded; }, "mesh reload after the fix");
  EXPECT_EQ(session_->mesh(live::MeshKind::Obj).indexCount(), 3u);
  ASSERT_EQ(fixed.meshWarnings.size(), 1u) << "a file without uvs is worth a warning";
  EXPECT_NE(fixed.meshWarnings[0].find("no uvs"), std::string::npos);
}

}  // namespace
