// The soak: thousands of reloads through the window's reload path (real
// files, the inotify FileWatcher, LiveReloader, the loop guard on as the
// window has it), alternating good shaders with broken ones of several kinds,
// saved in both styles. Every reload must take effect: a good one shows its
// own colour, a broken one keeps the last good colour and reports an error.
// After a warm-up, the GL objects alive and the resident memory must stay flat
// to the end, so a program, shader, buffer or texture left behind per reload,
// or a record kept per reload, fails it.
//
// PS_SOAK_RELOADS sets the count (default 2000; the sanitizer build runs
// fewer, since there every reload costs several times as much).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "render/camera.h"
#include "watch/atomic_write.h"
#include "watch/file_watcher.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using namespace ps;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 16;
constexpr int kHeight = 12;
// Resident memory may move this much between the warm-up and the end:
// allocator pages and Mesa's pools come and go, but one leaked 64x64 RGBA
// texture or one llvmpipe program per reload is far more over 2,000 reloads.
constexpr long long kRssToleranceBytes = 24ll << 20;

int soakReloads() {
  const char* value = std::getenv("PS_SOAK_RELOADS");
  const int n = value ? std::atoi(value) : 2000;
  return std::max(n, 40);
}

long long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * ::sysconf(_SC_PAGESIZE);
}

// The GL objects alive in the context, by kind. Names are probed from 1 to a
// little past the newest one that glGen*/glCreate* hands out now; Mesa hands
// out the lowest free name or the next after the highest, so every live
// object's name lies below that.
struct GlCensus {
  int programs = 0, shaders = 0, buffers = 0, textures = 0, framebuffers = 0, vertexArrays = 0;
  bool operator==(const GlCensus&) const = default;
};

std::string describe(const GlCensus& c) {
  return "programs " + std::to_string(c.programs) + ", shaders " + std::to_string(c.shaders) + ", buffers " +
         std::to_string(c.buffers) + ", textures " + std::to_string(c.textures) + ", framebuffers " +
         std::to_string(c.framebuffers) + ", vertex arrays " + std::to_string(c.vertexArrays);
}

template <typename Gen, typename Del, typename Is>
int countAlive(Gen gen, Del del, Is is) {
  GLuint top = 0;
  gen(1, &top);
  del(1, &top);
  int alive = 0;
  for (GLuint name = 1; name < top + 4096; ++name) alive += is(name) == GL_TRUE;
  return alive;
}

GlCensus takeCensus() {
  GlCensus c;
  const GLuint shaderTop = glCreateShader(GL_FRAGMENT_SHADER);
  glDeleteShader(shaderTop);
  for (GLuint name = 1; name < shaderTop + 4096; ++name) {
    c.programs += glIsProgram(name) == GL_TRUE;
    c.shaders += glIsShader(name) == GL_TRUE;
  }
  c.buffers = countAlive(glGenBuffers, glDeleteBuffers, glIsBuffer);
  c.textures = countAlive(glGenTextures, glDeleteTextures, glIsTexture);
  c.framebuffers = countAlive(glGenFramebuffers, glDeleteFramebuffers, glIsFramebuffer);
  c.vertexArrays = countAlive(glGenVertexArrays, glDeleteVertexArrays, glIsVertexArray);
  return c;
}

const char* const kVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
out vec3 vPosition;
void main() {
    vPosition = position;
    gl_Position = mvp * vec4(position, 1.0);
}
)glsl";

// Reload i's colour, in steps of 1/255 so the readback gives it exactly.
glm::ivec3 colourOf(int i) { return {(i * 7) % 256, (i * 13 + 50) % 256, (i / 3) % 256}; }

std::string goodFragment(int i) {
  const glm::ivec3 c = colourOf(i);
  // A loop, so the loop guard rewrites every good build, as it would the user's.
  return "#version 330 core\nin vec3 vPosition;\nuniform float time;\nout vec4 fragColor;\nvoid main() {\n"
         "    float k = 0.0;\n    for (int j = 0; j < 4; ++j) k += 0.0 * vPosition.x;\n"
         "    fragColor = vec4(vec3(" +
         std::to_string(c.r) + ".0, " + std::to_string(c.g) + ".0, " + std::to_string(c.b) +
         ".0) / 255.0 + k, 1.0);\n}\n";
}

// The kinds of broken save a user makes all day.
std::string brokenFragment(int i) {
  switch (i % 4) {
    case 0: return "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0) + ; }\n";
    case 1: return "#version 330 core\nout vec4 fragColor;\nvoid notMain() { fragColor = vec4(1.0); }\n";
    case 2:  // the varying's type differs from the vertex stage's: a link error
      return "#version 330 core\nin vec2 vPosition;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(vPosition, 0, 1); }\n";
    default: return "";
  }
}

class Soak : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("ps_soak_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
    files_ = {dir_ / "soak.vert", dir_ / "soak.frag", dir_ / "probe.png", dir_ / "normalmap.png"};
    save(files_.vertex, kVertex, false);
    save(files_.fragment, goodFragment(0), false);
    for (const fs::path& image : {files_.lightProbe, files_.normalMap}) {
      auto written = io::writeImage(image, test::solidImage(4, 4, {0.5f, 0.5f, 1.0f}));
      ASSERT_TRUE(written.ok()) << written.error();
    }
  }

  void TearDown() override {
    reloader_.reset();
    watcher_.reset();
    session_.reset();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  static void save(const fs::path& path, const std::string& text, bool atomic) {
    if (atomic) {
      auto saved = live::writeFileAtomically(path, text);
      ASSERT_TRUE(saved.ok()) << saved.error();
      return;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    ASSERT_TRUE(out.good()) << "cannot write " << path;
  }

  void start() {
    auto loaded = live::SceneSession::load({files_, 4}, io::loadImage);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    session_.emplace(std::move(*loaded));
    session_->shaders().setLoopGuardForEdits(live::LoopGuardOptions{});
    // Saves come back to back here; with the burst rule each would wait
    // 250 ms, as a script's would (that rule has its own tests).
    live::WatcherOptions options;
    options.coalesceBursts = false;
    watcher_ = std::make_unique<live::FileWatcher>(options);
    reloader_ = std::make_unique<live::LiveReloader>(*session_, *watcher_);
  }

  // The window's frame loop, until the save has been rebuilt (5 s deadline).
  bool pumpUntilRebuilt() {
    const auto end = Clock::now() + 5s;
    while (Clock::now() < end) {
      if (reloader_->poll().shadersRebuilt) return true;
      std::this_thread::sleep_for(1ms);
    }
    return false;
  }

  glm::ivec3 centrePixel() {
    live::ShaderSession& shaders = session_->shaders();
    const ps::Image image = test::renderFrame(shaders.program(), session_->mesh(live::MeshKind::Plane), camera_,
                                              params_, session_->textures(), kWidth, kHeight);
    shaders.markPresented();
    (void)shaders.takeLoopGuardReports();  // as the window does after a frame
    if (image.width != kWidth) return {-1, -1, -1};
    const glm::dvec4 p = test::pixel(image, kWidth / 2, kHeight / 2);
    return {int(std::lround(p.r * 255.0)), int(std::lround(p.g * 255.0)), int(std::lround(p.b * 255.0))};
  }

  fs::path dir_;
  live::SceneFiles files_;
  std::optional<live::SceneSession> session_;
  std::unique_ptr<live::FileWatcher> watcher_;
  std::unique_ptr<live::LiveReloader> reloader_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
};

std::string rgb(glm::ivec3 c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

TEST_F(Soak, ThousandsOfGoodAndBrokenReloadsAllTakeEffectAndLeaveGlObjectsAndMemoryFlat) {
  ASSERT_NO_FATAL_FAILURE(start());
  live::ShaderSession& shaders = session_->shaders();
  ASSERT_EQ(shaders.state(), live::ProgramState::Good) << shaders.lastOutcome().report();
  ASSERT_EQ(centrePixel(), colourOf(0)) << "the plane does not cover the image centre";

  const int reloads = soakReloads();
  const int warmUp = reloads / 10;
  GlCensus warmCensus;
  long long warmRss = 0;
  glm::ivec3 shown = colourOf(0);
  int failures = 0;
  for (int i = 1; i <= reloads && failures < 5; ++i) {
    const bool good = i % 2 == 0;
    ASSERT_NO_FATAL_FAILURE(save(files_.fragment, good ? goodFragment(i) : brokenFragment(i / 2), i % 3 == 0));
    if (!pumpUntilRebuilt()) {
      ADD_FAILURE() << "reload " << i << " was never rebuilt";
      ++failures;
      continue;
    }
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
      ADD_FAILURE() << "reload " << i << " left GL error 0x" << std::hex << error << std::dec;
      ++failures;
    }
    const bool ok = shaders.history().back().ok;
    if (ok != good) {
      ADD_FAILURE() << "reload " << i << (good ? " failed: " : " built: ") << shaders.lastOutcome().report();
      ++failures;
    }
    if (good) shown = colourOf(i);
    const glm::ivec3 seen = centrePixel();
    if (seen != shown) {
      ADD_FAILURE() << "after reload " << i << " (" << (good ? "good" : "broken") << ") the plane is " << rgb(seen)
                    << ", expected " << rgb(shown);
      ++failures;
    }
    if (i == warmUp) {
      warmCensus = takeCensus();
      warmRss = residentBytes();
    }
  }
  ASSERT_EQ(failures, 0);
  EXPECT_EQ(shaders.buildCount(), std::uint64_t(reloads) + 1);
  EXPECT_LE(shaders.history().size(), live::ShaderSession::kHistoryKept);

  const GlCensus endCensus = takeCensus();
  EXPECT_EQ(endCensus, warmCensus) << "after reload " << warmUp << ": " << describe(warmCensus) << "\nat the end ("
                                   << reloads << "): " << describe(endCensus);
  const long long endRss = residentBytes();
  std::printf("soak: %d reloads; GL objects %s; resident memory %.1f MiB after reload %d, %.1f MiB at the end\n",
              reloads, describe(endCensus).c_str(), warmRss / 1048576.0, warmUp, endRss / 1048576.0);
  EXPECT_LE(endRss - warmRss, kRssToleranceBytes)
      << "resident memory grew by " << (endRss - warmRss) / 1048576.0 << " MiB between reload " << warmUp
      << " and reload " << reloads;
}

}  // namespace
