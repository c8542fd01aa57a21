// The scene's textures read lazily and, in the window's way, on a worker
// thread (live/texture_loader.h, live/image_worker.h): only the images the
// program samples are decoded; streamed, the decode runs off the render
// thread and its result comes back through the worker's queue, the
// placeholder is bound until then, and the render thread uploads the pixels
// when it next takes the queue. Loaders that count their calls and wait for
// the test stand in for app/io, so nothing here depends on how fast a file
// decodes.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <chrono>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "gl_fixture.h"
#include "live/scene_session.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

// Counts calls by file name and, where told to, waits for the test first.
struct FakeImages {
  std::mutex mutex;
  std::vector<std::string> decoded;  // file names, in order
  std::vector<std::string> checked;
  std::thread::id decodedOn;
  std::shared_future<void> release;  // valid: decodes wait for it
  std::string failing;               // a file name whose decode fails
  std::string large;                 // a file name decoded at 64x64 instead of 4x2

  live::ImageLoader loader() {
    return [this](const fs::path& file) -> Result<ps::Image> {
      if (release.valid()) release.wait();
      std::lock_guard lock(mutex);
      decoded.push_back(file.filename().string());
      decodedOn = std::this_thread::get_id();
      if (file.filename() == failing) return fail("cannot read " + file.string() + ": not a readable PNG file");
      if (file.filename() == large) return test::solidImage(64, 64, {0.25f, 0.75f, 0.5f});
      return test::solidImage(4, 2, {0.25f, 0.75f, 0.5f});
    };
  }
  live::ImageChecker checker() {
    return [this](const fs::path& file) -> Status {
      std::lock_guard lock(mutex);
      checked.push_back(file.filename().string());
      return {};
    };
  }
  std::vector<std::string> decodedNow() {
    std::lock_guard lock(mutex);
    return decoded;
  }
};

class TextureStreamingTest : public test::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    dir_ = fs::temp_directory_path() / ("ps-texture-streaming-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // The fakes decode nothing; the files need only be there.
    for (const char* name : {"normal.png", "probe.png"}) std::ofstream(dir_ / name) << "x";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  live::SceneConfig config(const std::string& fragment, bool streamed) {
    live::SceneConfig c{{test::sourcePath("shaders/default.vert"), test::sourcePath("shaders/" + fragment),
                         dir_ / "probe.png", dir_ / "normal.png"},
                        4};
    c.checkImage = images_.checker();
    if (streamed) c.streamTextures = [this] { ++wakes_; };
    return c;
  }
  // Polls as the window's loop does until `done` or 20 s (a stuck worker
  // fails here instead of hanging the suite).
  template <class Done>
  std::vector<live::TextureEvent> pollUntil(live::SceneSession& s, Done done) {
    std::vector<live::TextureEvent> events;
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!done() && std::chrono::steady_clock::now() < giveUp) {
      for (auto& e : s.updateTextures()) events.push_back(std::move(e));
      if (!done()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return events;
  }

  fs::path dir_;
  FakeImages images_;
  std::atomic<int> wakes_{0};
};

std::vector<float> texels(const gl::Texture2D& t) {
  std::vector<float> out(std::size_t(t.width()) * t.height() * 4);
  glBindTexture(GL_TEXTURE_2D, t.id());
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, out.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return out;
}

TEST_F(TextureStreamingTest, OnlyTheSampledImageIsDecodedAndTheOtherWhenAProgramSamplesIt) {
  auto s = live::SceneSession::load(config("phong.frag", false), images_.loader());
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(images_.decodedNow(), std::vector<std::string>{"normal.png"});
  EXPECT_EQ(images_.checked, (std::vector<std::string>{"normal.png", "probe.png"}));
  EXPECT_EQ(s->textureState(live::TextureSlot::NormalMap), live::TextureState::Loaded);
  EXPECT_EQ(s->textureState(live::TextureSlot::LightProbe), live::TextureState::Unused);
  EXPECT_EQ(s->textures().normalMap.width(), 4);
  EXPECT_EQ(s->textures().lightProbe.width(), 1) << "an unsampled slot holds its placeholder";

  s->shaders().setSources({test::sourcePath("shaders/default.vert"), test::sourcePath("shaders/lightprobe.frag")});
  s->shaders().reload("test");
  EXPECT_TRUE(s->updateTextures().empty()) << "a read at once is reported by none but a failure";
  EXPECT_EQ(images_.decodedNow(), (std::vector<std::string>{"normal.png", "probe.png"}));
  EXPECT_EQ(s->textureState(live::TextureSlot::LightProbe), live::TextureState::Loaded);
  EXPECT_EQ(s->textures().lightProbe.width(), 4);
}

TEST_F(TextureStreamingTest, StreamedThePlaceholderIsBoundUntilTheWorkersImageIsTaken) {
  std::promise<void> go;
  images_.release = go.get_future().share();
  auto s = live::SceneSession::load(config("phong.frag", true), images_.loader());
  ASSERT_TRUE(s) << s.error();
  // The decode waits for `go`: load returned without it.
  EXPECT_TRUE(images_.decodedNow().empty());
  EXPECT_EQ(s->textureState(live::TextureSlot::NormalMap), live::TextureState::Loading);
  const auto& placeholder = s->textures().normalMap;
  ASSERT_EQ(placeholder.width(), 1);
  const auto flat = texels(placeholder);
  EXPECT_NEAR(flat[0], 0.5f, 0.01f);
  EXPECT_NEAR(flat[1], 0.5f, 0.01f);
  EXPECT_NEAR(flat[2], 1.0f, 0.01f);
  const auto grey = texels(s->textures().lightProbe);
  EXPECT_NEAR(grey[0], 0.5f, 0.01f);
  EXPECT_NEAR(grey[2], 0.5f, 0.01f);
  const auto revision = s->texturesRevision();
  EXPECT_TRUE(s->updateTextures().empty());

  go.set_value();
  const auto events = pollUntil(*s, [&] { return s->textureState(live::TextureSlot::NormalMap) != live::TextureState::Loading; });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].slot, live::TextureSlot::NormalMap);
  EXPECT_TRUE(events[0].status) << events[0].status.error();
  EXPECT_EQ(s->textureState(live::TextureSlot::NormalMap), live::TextureState::Loaded);
  EXPECT_EQ(s->textures().normalMap.width(), 4);
  EXPECT_EQ(s->textures().normalMap.height(), 2);
  EXPECT_GT(s->texturesRevision(), revision);
  EXPECT_NE(images_.decodedOn, std::this_thread::get_id()) << "the decode ran on the render thread";
  EXPECT_GE(wakes_.load(), 1) << "the worker did not wake the loop";
  // Nothing samples the probe: checked on the worker, never decoded.
  EXPECT_EQ(images_.decodedNow(), std::vector<std::string>{"normal.png"});
  EXPECT_EQ(s->textureState(live::TextureSlot::LightProbe), live::TextureState::Unused);
}

TEST_F(TextureStreamingTest, AStreamedFailureIsAnEventInWordsAndThePlaceholderStays) {
  images_.failing = "probe.png";
  auto s = live::SceneSession::load(config("lightprobe.frag", true), images_.loader());
  ASSERT_TRUE(s) << "streamed, a decode failure comes later, not from load: " << s.error();
  std::vector<live::TextureEvent> events = pollUntil(*s, [&] {
    return s->textureState(live::TextureSlot::LightProbe) != live::TextureState::Loading &&
           s->textureState(live::TextureSlot::NormalMap) != live::TextureState::Loading;
  });
  bool sawFailure = false;
  for (const auto& e : events) {
    if (e.slot != live::TextureSlot::LightProbe) continue;
    ASSERT_FALSE(e.status);
    EXPECT_NE(e.status.error().find("probe.png: not a readable PNG file"), std::string::npos) << e.status.error();
    sawFailure = true;
  }
  EXPECT_TRUE(sawFailure);
  EXPECT_EQ(s->textureState(live::TextureSlot::LightProbe), live::TextureState::Failed);
  EXPECT_EQ(s->textures().lightProbe.width(), 1) << "the placeholder stays";
  EXPECT_EQ(s->textureState(live::TextureSlot::NormalMap), live::TextureState::Loaded);
}

// The window lets small images into its first scene frame and holds large
// ones until that frame is on screen (ui/ide_app.cpp). The worker reads in
// order, normal map first: once the probe's result is taken, the normal
// map's was already in the queue, so it was held and not merely late.
TEST_F(TextureStreamingTest, AHoldKeepsLargeImagesQueuedAndLetsSmallOnesThrough) {
  const fs::path both = dir_ / "both.frag";
  std::ofstream(both) << "#version 330 core\nuniform sampler2D normalMap;\nuniform sampler2D lightProbe;\n"
                         "in vec2 vUv;\nout vec4 colour;\n"
                         "void main() { colour = texture(normalMap, vUv) + texture(lightProbe, vUv); }\n";
  images_.large = "normal.png";
  live::SceneConfig c = config("phong.frag", true);
  c.files.fragment = both;
  auto s = live::SceneSession::load(c, images_.loader());
  ASSERT_TRUE(s) << s.error();
  ASSERT_EQ(s->shaders().state(), live::ProgramState::Good) << s->shaders().lastOutcome().rawLog;
  s->holdTextureUploadsAbove(100);

  pollUntil(*s, [&] { return s->textureState(live::TextureSlot::LightProbe) == live::TextureState::Loaded; });
  ASSERT_EQ(s->textureState(live::TextureSlot::LightProbe), live::TextureState::Loaded);
  EXPECT_EQ(s->textures().lightProbe.width(), 4) << "8 texels: under the hold's 100, uploaded";
  EXPECT_EQ(images_.decodedNow(), (std::vector<std::string>{"normal.png", "probe.png"}));
  EXPECT_EQ(s->textureState(live::TextureSlot::NormalMap), live::TextureState::Loading) << "4096 texels: held";
  EXPECT_EQ(s->textures().normalMap.width(), 1) << "the placeholder stays while the image is held";

  s->holdTextureUploadsAbove(live::TextureLoader::kHoldNone);
  const auto events = s->updateTextures();
  ASSERT_EQ(events.size(), 1u) << "the held image is taken at once, with no new read";
  EXPECT_EQ(events[0].slot, live::TextureSlot::NormalMap);
  EXPECT_EQ(s->textureState(live::TextureSlot::NormalMap), live::TextureState::Loaded);
  EXPECT_EQ(s->textures().normalMap.width(), 64);
  EXPECT_EQ(images_.decodedNow().size(), 2u);
}

TEST_F(TextureStreamingTest, AMissingFileFailsTheStartStreamedToo) {
  live::SceneConfig c = config("phong.frag", true);
  c.files.lightProbe = dir_ / "no_such_probe.png";
  auto s = live::SceneSession::load(c, images_.loader());
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().find("no_such_probe.png: no such file"), std::string::npos) << s.error();
}

}  // namespace
