// The hostile corpus's images, OBJ files and presets (tests/corpus) in the
// window (issue 16): where `render` exits 2, the window says the same words
// in the Log and goes on. A broken image saved over the normal map keeps the
// last good image; a broken OBJ saved over the mesh keeps the last good mesh;
// an odd but valid image (16-bit, 1, 2 or 4 channels) loads; a bad preset at
// start is a warning. Each case is followed by a good file, so that each
// message is seen fresh, and the session ends by showing a good shader saved
// after all of it. The Log is read from the item map's "log messages" state
// (app/ui/ide_app.cpp), the rest from its "textures", "mesh" and "shaders".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "file_helpers.h"
#include "gui_test.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::readFile;
using ps::test::stateField;
using ps::test::waitFor;
using ps::test::writeFile;

namespace {

const fs::path kSource(PS_SOURCE_DIR);

fs::path corpus(const std::string& file) { return kSource / "tests/corpus" / file; }

std::string solidGreen() {
  return "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(0.0, 1.0, 0.0, 1.0); }\n";
}

class HostileFilesWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-hostile-files-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"shaders/default.vert", "shaders/phong.frag", "images/normalmap.png",
                          "images/lightprobe.jpg", "assets/meshes/boat.obj"})
      fs::copy_file(kSource / f, dir_ / fs::path(f).filename());
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  std::vector<std::string> args(std::vector<std::string> extra = {}) const {
    std::vector<std::string> a{(dir_ / "default.vert").string(), (dir_ / "phong.frag").string(),
                               (dir_ / "lightprobe.jpg").string(), (dir_ / "normalmap.png").string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  // Waits until the item-map state `key` satisfies `done`, and returns it.
  template <class Done>
  static std::string waitState(GuiSession& app, const std::string& key, Done done) {
    std::string state;
    waitFor(
        [&] {
          state = app.state(key).value_or("");
          return done(state);
        },
        std::chrono::seconds(60));
    return state;
  }
  static std::string logMessages(GuiSession& app) { return app.state("log messages").value_or(""); }
  // The good shader saved after everything else shows: the viewport's centre
  // turns green (left 58%, top 66% of the window; ide_layout.h).
  void expectAGoodSaveShows(GuiSession& app) {
    writeFile(dir_ / "phong.frag", solidGreen());
    float green = 0.0f;
    for (int attempt = 0; attempt < 60 && green < 0.9f; ++attempt) {
      const fs::path shot = dir_ / "after.png";
      ASSERT_TRUE(app.capture(shot));
      auto image = ps::io::loadImage(shot);
      ASSERT_TRUE(image) << image.error();
      green = image->at(int(image->width * 0.29f), int(image->height * 0.36f))[1];
    }
    EXPECT_GT(green, 0.9f) << "the good shader saved after the broken files does not show\n" << app.log();
  }
  fs::path dir_;
};

TEST_F(HostileFilesWindow, EachBrokenImageIsInTheLogTheLastGoodStaysAndOddValidOnesLoad) {
  GuiSession app(dir_, args());
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  const auto loadedAfter = [](long long revision) {
    return [revision](const std::string& s) {
      return s.find("normalMap=loaded") == 0 && stateField(s, "revision") > revision;
    };
  };
  std::string textures = waitState(app, "textures", loadedAfter(-1));
  ASSERT_EQ(textures.find("normalMap=loaded"), 0u) << textures << "\n" << app.log();

  const fs::path normal = dir_ / "normalmap.png";
  const std::pair<const char*, const char*> broken[] = {
      {"images/empty.png", "normalmap.png: the file is empty (0 bytes)"},
      {"images/truncated.png", "normalmap.png: not a readable PNG file"},
      {"images/corrupt_body.jpg", "normalmap.png: not a readable"},
      {"images/huge_header.png", "images may be at most 8192 pixels on each side"},
  };
  const char* valid[] = {"images/sixteen_bit.png", "images/grey.png", "images/grey_alpha.png", "images/rgba.png"};
  for (std::size_t i = 0; i < std::size(broken); ++i) {
    // Named copies: a lambda may not capture a structured binding before
    // C++20's rule reached clang 16, and CI's sanitized build uses clang 14.
    const char* const file = broken[i].first;
    const char* const words = broken[i].second;
    const long long revision = stateField(textures, "revision");
    writeFile(normal, readFile(corpus(file)));
    ASSERT_TRUE(waitFor([&] { return logMessages(app).find(words) != std::string::npos; }, std::chrono::seconds(60)))
        << file << ": the Log does not say \"" << words << "\": " << logMessages(app) << "\n" << app.log();
    textures = app.state("textures").value_or("");
    EXPECT_EQ(stateField(textures, "revision"), revision) << file << ": the last good image should stay: " << textures;

    // An odd but valid image next: it loads, and the Log's image error goes.
    writeFile(normal, readFile(corpus(valid[i])));
    textures = waitState(app, "textures", loadedAfter(revision));
    EXPECT_GT(stateField(textures, "revision"), revision) << valid[i] << " did not load: " << textures << "\n"
                                                          << logMessages(app);
    EXPECT_EQ(logMessages(app).find("image:"), std::string::npos) << valid[i] << ": " << logMessages(app);
  }
  expectAGoodSaveShows(app);
}

TEST_F(HostileFilesWindow, EachBrokenObjIsInTheLogAndTheLastGoodMeshStays) {
  const fs::path mesh = dir_ / "boat.obj";
  const std::string good = readFile(mesh);
  GuiSession app(dir_, args({"--mesh", mesh.string()}));
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  std::string state = waitState(app, "mesh", [](const std::string& s) { return stateField(s, "revision") >= 0; });
  ASSERT_EQ(stateField(state, "failed"), 0) << state << "\n" << app.log();

  const std::pair<const char*, const char*> broken[] = {
      {"meshes/garbage.obj", "boat.obj: no faces (f lines) to draw; is it a Wavefront OBJ file?"},
      {"meshes/index_out_of_range.obj", "boat.obj:4: position index 7 names none of the file's 3 positions"},
      {"meshes/huge_index.obj", "boat.obj:6: position index 99999999999 names none of the file's 3 positions"},
  };
  for (const auto& [file, words] : broken) {
    const long long revision = stateField(state, "revision");
    writeFile(mesh, readFile(corpus(file)));
    state = waitState(app, "mesh", [](const std::string& s) { return stateField(s, "failed") == 1; });
    EXPECT_EQ(stateField(state, "failed"), 1) << file << ": " << state;
    EXPECT_EQ(stateField(state, "revision"), revision) << file << ": the last good mesh should stay";
    EXPECT_NE(logMessages(app).find(words), std::string::npos) << file << ": " << logMessages(app);
    EXPECT_NE(logMessages(app).find("the last good mesh stays"), std::string::npos) << logMessages(app);

    writeFile(mesh, good);
    state = waitState(app, "mesh", [&](const std::string& s) {
      return stateField(s, "failed") == 0 && stateField(s, "revision") > revision;
    });
    EXPECT_GT(stateField(state, "revision"), revision) << "the good OBJ saved after " << file << " did not load";
    EXPECT_EQ(logMessages(app).find(words), std::string::npos) << logMessages(app);
  }
  expectAGoodSaveShows(app);
}

TEST_F(HostileFilesWindow, ABadPresetAtStartIsAWarningAndTheWindowWorks) {
  {
    std::ofstream deep(dir_ / "deep.json");
    deep << "{\"shininess\": " << std::string(100000, '[') << std::string(100000, ']') << "}";
    std::ofstream huge(dir_ / "huge.json");
    huge << "{\"materialDiffuse\": [0";
    for (int i = 0; i < 300000; ++i) huge << ",0";
    huge << "]}";
  }
  const std::pair<fs::path, const char*> cases[] = {
      {corpus("presets/truncated.json"), "truncated.json:1:20: not valid JSON"},
      {corpus("presets/wrong_types.json"),
       "wrong_types.json: shininess: expected a number, true/false or an array of them, got string"},
      {dir_ / "deep.json", "deep.json: shininess: expected a number, true/false or an array of them"},
      {dir_ / "huge.json", "huge.json: materialDiffuse takes 3 values, got 300001"},
  };
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    const fs::path& preset = cases[i].first;
    const char* const words = cases[i].second;
    GuiSession app(dir_, args({"--preset", preset.string()}));
    ASSERT_TRUE(app.hasWindow()) << preset << ": no window appeared; program log:\n" << app.log();
    const std::string shaders =
        waitState(app, "shaders", [](const std::string& s) { return stateField(s, "builds") >= 1; });
    EXPECT_EQ(stateField(shaders, "ok"), 1) << preset << ": " << shaders;
    ASSERT_TRUE(waitFor([&] { return logMessages(app).find(words) != std::string::npos; }, std::chrono::seconds(30)))
        << preset << ": the Log does not say \"" << words << "\": " << logMessages(app) << "\n" << app.log();
    EXPECT_NE(logMessages(app).find("warning: "), std::string::npos) << logMessages(app);
    if (i + 1 == std::size(cases)) expectAGoodSaveShows(app);
  }
}

}  // namespace
