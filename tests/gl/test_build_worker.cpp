// The build thread (shader/build_worker.h) on a second EGL context of the
// test's share group, and the reloader that sends it an edit's build
// (live/live_reloader.h):
// - a build on the worker links, warms up on the worker's thread and comes
//   back without a program; the same text built here draws its colour;
// - the window (this thread) draws on after the worker and its context go;
// - a failed compile comes back with its file and line and no program;
// - a newer build for the same owner replaces one not begun, and forget()
//   drops the running one's result;
// - through the reloader, the old program draws until the worker's build is
//   taken in, and then the new one does.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "render/plane.h"
#include "render/warm_up.h"
#include "shader/build_worker.h"
#include "watch/atomic_write.h"
#include "watch/file_watcher.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using namespace ps;
using Clock = std::chrono::steady_clock;

constexpr int kSize = 32;

const char* const kVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)glsl";

std::string solidFragment(const std::string& rgb) {
  return "#version 330 core\nout vec4 fragColor;\nvoid main() {\n    fragColor = vec4(" + rgb + ", 1.0);\n}\n";
}

// Line 3 holds the error.
const char* const kBrokenFragment = "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = ; }\n";

void write(const fs::path& path, const std::string& text) {
  auto saved = live::writeFileAtomically(path, text);
  ASSERT_TRUE(saved.ok()) << saved.error();
}

// A latch the warm-up waits on, so that a test can hold a build running.
class Gate {
 public:
  void open() {
    std::lock_guard lock(m_);
    open_ = true;
    cv_.notify_all();
  }
  void pass() {
    std::unique_lock lock(m_);
    cv_.wait(lock, [this] { return open_; });
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool open_ = false;
};

class BuildWorkerTest : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    std::string why;
    auto context = test::sharedGlContext(&why);
    if (!context) {
      if (test::runningUnderCi()) FAIL() << "no shared EGL context under CI: " << why;
      GTEST_SKIP() << "no shared EGL context: " << why;
    }
    auto worker = live::BuildWorker::start(std::move(context), [this] { ++wakes_; });
    ASSERT_TRUE(worker.ok()) << worker.error();
    worker_ = std::move(*worker);
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("ps_build_worker_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
    write(dir_ / "a.vert", kVertex);
    write(dir_ / "a.frag", solidFragment("0.0, 1.0, 0.0"));
    write(dir_ / "broken.frag", kBrokenFragment);
  }

  void TearDown() override {
    reloader_.reset();
    watcher_.reset();
    session_.reset();
    worker_.reset();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  live::ProgramSources sources(const std::string& fragment) const {
    live::ProgramSources s;
    s.vertex = dir_ / "a.vert";
    s.fragment = dir_ / fragment;
    return s;
  }

  // Waits for owner's finished build, 10 s at most.
  std::optional<live::FinishedBuild> waitFor(const void* owner) {
    const auto end = Clock::now() + 10s;
    while (Clock::now() < end) {
      if (auto done = worker_->take(owner)) return done;
      std::this_thread::sleep_for(2ms);
    }
    ADD_FAILURE() << "no build came back within 10 s";
    return std::nullopt;
  }

  // The centre pixel of the plane drawn with program, on this thread.
  glm::dvec4 centre(const gl::Program& program) {
    const render::GpuMesh mesh = render::GpuMesh::upload(render::makePlane(4));
    render::SceneTextures textures{test::flatNormalMap(), test::flatNormalMap(), {}};
    const ps::Image image = test::renderFrame(program, mesh, camera_, params_, textures, kSize, kSize);
    if (image.width != kSize) return {};
    return test::pixel(image, kSize / 2, kSize / 2);
  }

  std::unique_ptr<live::BuildWorker> worker_;
  std::atomic<int> wakes_{0};
  fs::path dir_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
  std::optional<live::SceneSession> session_;
  std::unique_ptr<live::FileWatcher> watcher_;
  std::unique_ptr<live::LiveReloader> reloader_;
  const int owner_ = 0;
};

TEST_F(BuildWorkerTest, ABuildLinksOnTheWorkerAndComesBackWithoutItsProgram) {
  std::atomic<bool> warmedElsewhere{false};
  const auto self = std::this_thread::get_id();
  worker_->submit(&owner_, sources("a.frag"), [&](const gl::Program& p) {
    warmedElsewhere = std::this_thread::get_id() != self && p.id() != 0;
  });
  auto done = waitFor(&owner_);
  ASSERT_TRUE(done.has_value());
  EXPECT_TRUE(done->linked) << done->outcome.report();
  EXPECT_FALSE(done->outcome.program.has_value()) << "a program made on the worker came to this thread";
  EXPECT_TRUE(warmedElsewhere) << "the warm-up did not run on the worker's thread with the program";
  EXPECT_GT(wakes_.load(), 0) << "the worker did not call wake() after the build";
  EXPECT_FALSE(worker_->pending(&owner_));
  EXPECT_GE(done->outcome.dependencies.size(), 2u);
  auto here = live::buildProgram(done->sources);
  ASSERT_TRUE(here.ok()) << here.report();
  const glm::dvec4 p = centre(*here.program);
  EXPECT_NEAR(p.g, 1.0, 0.02);
  EXPECT_NEAR(p.r, 0.0, 0.02);
}

TEST_F(BuildWorkerTest, TheWindowDrawsOnAfterTheWorkerGoes) {
  // The warm-up as the window makes it: the plane's buffers and the textures
  // of this thread's objects, bound and drawn with on the worker's context.
  const render::GpuMesh mesh = render::GpuMesh::upload(render::makePlane(4));
  const render::SceneTextures textures{test::flatNormalMap(), test::flatNormalMap(), {}};
  const render::WarmUpState state = render::warmUpStateOf(mesh, textures, render::TargetColour::Unorm8, 4);
  std::atomic<bool> drew{false};
  worker_->submit(&owner_, sources("a.frag"), [&](const gl::Program& p) { drew = render::warmUpDraw(p, state); });
  auto done = waitFor(&owner_);
  ASSERT_TRUE(done.has_value() && done->linked);
  EXPECT_TRUE(drew) << "the warm-up could not make its target";
  EXPECT_GT(done->warmUpMs, 0.0);
  {
    auto here = live::buildProgram(done->sources);
    ASSERT_TRUE(here.ok()) << here.report();
    EXPECT_NEAR(centre(*here.program).g, 1.0, 0.02);
  }
  // A scene switch ends the window's worker; the window draws on.
  worker_.reset();
  auto after = live::buildProgram(sources("a.frag"));
  ASSERT_TRUE(after.ok()) << after.report();
  EXPECT_NEAR(centre(*after.program).g, 1.0, 0.02);
  const ps::Image again = test::renderFrame(*after.program, mesh, camera_, params_, textures, kSize, kSize);
  ASSERT_EQ(again.width, kSize);
  EXPECT_NEAR(test::pixel(again, kSize / 2, kSize / 2).g, 1.0, 0.02);
}

TEST_F(BuildWorkerTest, AFailedCompileComesBackWithItsLineAndNoProgram) {
  bool warmed = false;
  worker_->submit(&owner_, sources("broken.frag"), [&](const gl::Program&) { warmed = true; });
  auto done = waitFor(&owner_);
  ASSERT_TRUE(done.has_value());
  EXPECT_FALSE(done->outcome.ok());
  EXPECT_FALSE(warmed) << "a failed build was warmed up";
  bool atLine = false;
  for (const auto& d : done->outcome.diagnostics)
    atLine = atLine || (d.severity == live::Severity::Error && d.line == 3 && d.file.ends_with("broken.frag"));
  EXPECT_TRUE(atLine) << done->outcome.report();
}

TEST_F(BuildWorkerTest, ANewerBuildReplacesOneNotBegunAndForgetDropsTheRunningOne) {
  Gate gate;
  std::atomic<int> warmUps{0};
  const auto held = [&](const gl::Program&) {
    ++warmUps;
    gate.pass();
  };
  const std::uint64_t first = worker_->submit(&owner_, sources("a.frag"), held);
  // The first is running (held in its warm-up) before the next two come.
  const auto end = Clock::now() + 10s;
  while (warmUps.load() == 0 && Clock::now() < end) std::this_thread::sleep_for(1ms);
  ASSERT_EQ(warmUps.load(), 1);
  worker_->submit(&owner_, sources("a.frag"), held);
  const std::uint64_t third = worker_->submit(&owner_, sources("a.frag"), [&](const gl::Program&) { ++warmUps; });
  gate.open();
  std::optional<live::FinishedBuild> last;
  while (Clock::now() < end && (worker_->pending(&owner_) || !last || last->ticket != third)) {
    if (auto done = worker_->take(&owner_)) last = std::move(done);
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->ticket, third);
  EXPECT_EQ(warmUps.load(), 2) << "the second build, replaced before it began, ran anyway";
  EXPECT_GT(third, first);

  // forget() while a build runs: its result never comes.
  Gate second;
  std::atomic<bool> running{false};
  worker_->submit(&owner_, sources("a.frag"), [&](const gl::Program&) {
    running = true;
    second.pass();
  });
  while (!running.load() && Clock::now() < end) std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(running.load());
  worker_->forget(&owner_);
  second.open();
  while (worker_->pending(&owner_) && Clock::now() < end) std::this_thread::sleep_for(1ms);
  EXPECT_FALSE(worker_->take(&owner_).has_value()) << "a forgotten build came back";
}

// building() is what a quit asks before it hides the window (the
// destructor will wait): true only while a build runs.
TEST_F(BuildWorkerTest, BuildingIsTrueOnlyWhileABuildRuns) {
  EXPECT_FALSE(worker_->building());
  Gate gate;
  std::atomic<bool> running{false};
  worker_->submit(&owner_, sources("a.frag"), [&](const gl::Program&) {
    running = true;
    gate.pass();
  });
  const auto end = Clock::now() + 10s;
  while (!running.load() && Clock::now() < end) std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(running.load());
  EXPECT_TRUE(worker_->building());
  gate.open();
  ASSERT_TRUE(waitFor(&owner_).has_value());
  EXPECT_FALSE(worker_->building());
}

TEST_F(BuildWorkerTest, TheReloaderDrawsTheOldProgramUntilTheWorkersBuildIsTakenIn) {
  const fs::path probe = dir_ / "probe.png", normals = dir_ / "normals.png";
  for (const auto& image : {probe, normals}) {
    auto written = io::writeImage(image, test::solidImage(4, 4, {0.5f, 0.5f, 1.0f}));
    ASSERT_TRUE(written.ok()) << written.error();
  }
  auto loaded = live::SceneSession::load({{dir_ / "a.vert", dir_ / "a.frag", probe, normals}, 4}, io::loadImage);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  session_.emplace(std::move(*loaded));
  watcher_ = std::make_unique<live::FileWatcher>(live::WatcherOptions{});
  reloader_ = std::make_unique<live::LiveReloader>(*session_, *watcher_);
  Gate gate;
  reloader_->buildEditsOn(worker_.get(), [&gate] { return [&gate](const gl::Program&) { gate.pass(); }; });
  const auto frame = [this] {
    return test::pixel(test::renderFrame(session_->shaders().program(), session_->mesh(live::MeshKind::Plane),
                                         camera_, params_, session_->textures(), kSize, kSize),
                       kSize / 2, kSize / 2);
  };
  EXPECT_NEAR(frame().g, 1.0, 0.02);

  write(dir_ / "a.frag", solidFragment("0.0, 0.0, 1.0"));
  const auto end = Clock::now() + 10s;
  while (!reloader_->buildPending() && Clock::now() < end) {
    EXPECT_FALSE(reloader_->poll().shadersRebuilt);
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_TRUE(reloader_->buildPending()) << "the save was not sent to the worker";
  // The worker is held in the warm-up: frames go on with the old program.
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(reloader_->poll().shadersRebuilt);
    EXPECT_NEAR(frame().g, 1.0, 0.02) << "the old program is gone before the new one is ready";
  }
  const std::uint64_t builds = session_->shaders().buildCount();
  gate.open();
  live::ReloadStep step;
  while (!step.shadersRebuilt && Clock::now() < end) {
    step = reloader_->poll();
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_TRUE(step.shadersRebuilt) << "the worker's build was not taken in";
  EXPECT_TRUE(step.shaderSaveEnded.has_value()) << "the save's end is lost on the way through the worker";
  EXPECT_FALSE(reloader_->buildPending());
  EXPECT_EQ(session_->shaders().buildCount(), builds + 1);
  const glm::dvec4 p = frame();
  EXPECT_NEAR(p.b, 1.0, 0.02);
  EXPECT_NEAR(p.g, 0.0, 0.02);
}

}  // namespace
