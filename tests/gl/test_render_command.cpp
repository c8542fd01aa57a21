// The real program's headless renderer, run as a user would:
//   ProgrammableShading render VERT FRAG LIGHTPROBE NORMALMAP --out FILE ...
// every shipped shader pair on both meshes, and the failures a user can fix
// (exit status 2, a message naming the file, no output image).
//
// The program makes its own EGL context; the tests that need one probe for it
// in-process first and follow the GL tests' policy (skip, or fail under
// CI=true). A missing file is reported before any context is made, so those
// tests run everywhere.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "gl_fixture.h"
#include "run_program.h"
#include "io/image_io.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

constexpr int kExitInput = 2;  // app/cli/exit_codes.h: a failure the user can fix
const char* const kSize = "96x72";

using test::RunResult;
using test::runProgram;

int countLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(PS_APP_BINARY)) << "the program is not built: " << PS_APP_BINARY;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) c = (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';  // "Suite/Test/0"
    dir_ = fs::temp_directory_path() / ("ps_render_command_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    ASSERT_TRUE(fs::create_directories(dir_));
    // Small images of the program's own kinds (8-bit PNG, as shipped): a flat
    // normal map and a probe with a colour gradient.
    ASSERT_TRUE(io::writeImage(normalMap(), test::solidImage(8, 8, {0.5f, 0.5f, 1.0f})));
    ps::Image probe(32, 32, 4);
    for (int y = 0; y < 32; ++y) {
      for (int x = 0; x < 32; ++x) {
        float* p = probe.at(x, y);
        p[0] = (x + 0.5f) / 32.0f;
        p[1] = 1.0f - (y + 0.5f) / 32.0f;
        p[2] = 0.5f;
        p[3] = 1.0f;
      }
    }
    ASSERT_TRUE(io::writeImage(lightProbe(), probe));
  }

  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  fs::path normalMap() const { return dir_ / "normal.png"; }
  fs::path lightProbe() const { return dir_ / "probe.png"; }
  static std::string shader(const std::string& name) { return test::sourcePath("shaders/" + name).string(); }

  RunResult render(const std::string& vert, const std::string& frag, const std::string& probe,
                   const std::string& normal, const fs::path& out, const std::string& mesh = "plane") {
    return runProgram({"render", vert, frag, probe, normal, "--out", out.string(), "--mesh", mesh, "--size", kSize,
                       "--samples", "0", "--plane-quads", "64"});
  }

  // Checks a rendered file: the asked-for size, a lit object on a black
  // background, and shading that varies. Returns the image.
  ps::Image expectRendered(const fs::path& out) {
    EXPECT_TRUE(fs::exists(out)) << out << " was not written";
    if (!fs::exists(out)) return {};
    EXPECT_GT(fs::file_size(out), 200u) << out << " is suspiciously small";
    auto image = io::loadImage(out);
    EXPECT_TRUE(image) << image.error();
    if (!image) return {};
    EXPECT_EQ(image->width, 96);
    EXPECT_EQ(image->height, 72);
    int lit = 0;
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < image->height; ++y) {
      for (int x = 0; x < image->width; ++x) {
        const glm::dvec4 c = test::pixel(*image, x, y);
        if (c.r > 0.0 || c.g > 0.0 || c.b > 0.0) ++lit;
        colours.insert({int(c.r * 255 + 0.5), int(c.g * 255 + 0.5), int(c.b * 255 + 0.5)});
      }
    }
    const int total = image->width * image->height;
    EXPECT_GE(lit, total / 10) << "too little of the image is lit";
    EXPECT_LE(lit, total * 9 / 10) << "the background should be black";
    EXPECT_GE(colours.size(), 16u) << "the image has too few distinct colours to be shaded";
    return std::move(*image);
  }

  fs::path dir_;
};

struct ShaderPair {
  const char* vertex;
  const char* fragment;
};
constexpr ShaderPair kShippedPairs[] = {{"default.vert", "phong.frag"},
                                        {"displacement.vert", "phong.frag"},
                                        {"default.vert", "lightprobe.frag"},
                                        {"displacement.vert", "lightprobe.frag"}};

double fractionDiffering(const ps::Image& a, const ps::Image& b) {
  if (a.empty() || a.width != b.width || a.height != b.height) return 0.0;
  int differing = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const glm::dvec4 p = test::pixel(a, x, y), q = test::pixel(b, x, y);
      differing += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) > 3.0 / 255.0;
    }
  }
  return double(differing) / (a.width * a.height);
}

class RenderEveryPair : public RenderCommandTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(RenderEveryPair, WritesAShadedImage) {
  PS_REQUIRE_GL_CONTEXT();
  const std::string mesh = GetParam();
  std::vector<ps::Image> images;
  for (const ShaderPair& pair : kShippedPairs) {
    SCOPED_TRACE(std::string(pair.vertex) + " + " + pair.fragment + " on the " + mesh);
    const fs::path out = dir_ / (mesh + "_" + pair.vertex + "_" + pair.fragment + ".png");
    const RunResult r = render(shader(pair.vertex), shader(pair.fragment), lightProbe().string(),
                               normalMap().string(), out, mesh);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("error"), std::string::npos) << r.output;
    images.push_back(expectRendered(out));
  }
  ASSERT_EQ(images.size(), 4u);
  // Each shader matters: displacement moves the plane's waves (the teapot is
  // displaced too), and the probe shader is not the Phong one.
  if (mesh == "plane") {
    EXPECT_GE(fractionDiffering(images[0], images[1]), 0.05) << "displacement.vert changes nothing on the plane";
    EXPECT_GE(fractionDiffering(images[2], images[3]), 0.05) << "displacement.vert changes nothing on the plane";
  }
  EXPECT_GE(fractionDiffering(images[0], images[2]), 0.05) << "lightprobe.frag looks like phong.frag";
}

INSTANTIATE_TEST_SUITE_P(Meshes, RenderEveryPair, ::testing::Values("plane", "teapot"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

TEST_F(RenderCommandTest, MissingShaderFileIsAnInputError) {
  const fs::path missing = dir_ / "no_such_shader.vert";
  const fs::path out = dir_ / "x.png";
  const RunResult r = render(missing.string(), shader("phong.frag"), lightProbe().string(), normalMap().string(), out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  EXPECT_NE(r.output.find("no_such_shader.vert"), std::string::npos) << "the message must name the file:\n" << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderCommandTest, MissingImageIsAnInputError) {
  const fs::path out = dir_ / "x.png";
  {
    const RunResult r = render(shader("default.vert"), shader("lightprobe.frag"), (dir_ / "no_such_probe.png").string(),
                               normalMap().string(), out);
    EXPECT_EQ(r.exitCode, kExitInput) << r.output;
    EXPECT_NE(r.output.find("no_such_probe.png"), std::string::npos) << "the message must name the file:\n" << r.output;
  }
  {
    const RunResult r = render(shader("default.vert"), shader("phong.frag"), lightProbe().string(),
                               (dir_ / "no_such_normals.png").string(), out);
    EXPECT_EQ(r.exitCode, kExitInput) << r.output;
    EXPECT_NE(r.output.find("no_such_normals.png"), std::string::npos) << "the message must name the file:\n"
                                                                       << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

// A directory where a file belongs is named as a directory, whichever of the
// four files it stands for; it exists, so "cannot find" would mislead. This
// is found before any context is made, for the window too.
TEST_F(RenderCommandTest, DirectoryAsAFileSaysItIsADirectory) {
  const fs::path adir = dir_ / "adir";
  ASSERT_TRUE(fs::create_directory(adir));
  const fs::path out = dir_ / "x.png";
  const std::string expected = adir.string() + " is a directory, not a file";
  const std::vector<std::string> good{shader("default.vert"), shader("phong.frag"), lightProbe().string(),
                                      normalMap().string()};
  for (std::size_t slot = 0; slot < good.size(); ++slot) {
    std::vector<std::string> files = good;
    files[slot] = adir.string();
    SCOPED_TRACE("the directory in place " + std::to_string(slot + 1));
    const RunResult r = render(files[0], files[1], files[2], files[3], out);
    EXPECT_EQ(r.exitCode, kExitInput) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("cannot find"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
  // The window resolves its files the same way, before it opens.
  const RunResult window = runProgram({adir.string(), shader("phong.frag")});
  EXPECT_EQ(window.exitCode, kExitInput) << window.output;
  EXPECT_NE(window.output.find(expected), std::string::npos) << window.output;
}

// A binary file given as a shader, root or included, is named as not GLSL
// text (watch/text_file.h's rule) instead of failing to parse at 1:1.
TEST_F(RenderCommandTest, BinaryFileAsAShaderSaysItIsNotGlslText) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path out = dir_ / "x.png";
  const std::string expected = normalMap().string() + " is not GLSL text (it holds NUL bytes)";
  for (bool asVertex : {false, true}) {
    SCOPED_TRACE(asVertex ? "as the vertex shader" : "as the fragment shader");
    const std::string png = normalMap().string();
    const RunResult r = asVertex ? render(png, shader("phong.frag"), lightProbe().string(), png, out)
                                 : render(shader("default.vert"), png, lightProbe().string(), png, out);
    EXPECT_EQ(r.exitCode, kExitInput) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("syntax error"), std::string::npos) << "the driver should never see it:\n" << r.output;
    EXPECT_EQ(r.output.find(png + ":1:1"), std::string::npos) << r.output;
  }
  // Through an #include, the message says which line included it.
  const fs::path includer = dir_ / "includes_png.frag";
  std::ofstream(includer) << "#version 330 core\n#include \"normal.png\"\nout vec4 fragColor;\n"
                             "void main() { fragColor = vec4(1.0); }\n";
  const RunResult r = render(shader("default.vert"), includer.string(), lightProbe().string(),
                             normalMap().string(), out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  EXPECT_NE(r.output.find("includes_png.frag:2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot include \"normal.png\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is not GLSL text (it holds NUL bytes)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// A file that is there but is no image is found only when it is decoded,
// after the context is made.
TEST_F(RenderCommandTest, UnreadableImageIsAnInputError) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path fake = dir_ / "not_an_image.png";
  std::ofstream(fake) << "this is not a PNG file\n";
  const fs::path out = dir_ / "x.png";
  const RunResult r = render(shader("default.vert"), shader("phong.frag"), lightProbe().string(), fake.string(), out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  EXPECT_NE(r.output.find("not_an_image.png"), std::string::npos) << "the message must name the file:\n" << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderCommandTest, ShaderSyntaxErrorNamesFileAndLine) {
  PS_REQUIRE_GL_CONTEXT();
  // phong.frag with one broken statement right after "void main() {".
  const std::string original = test::readFileText(shader("phong.frag"));
  const std::size_t mainAt = original.find("void main() {");
  ASSERT_NE(mainAt, std::string::npos);
  const std::size_t insertAt = original.find('\n', mainAt) + 1;
  const int brokenLine = countLines(original.substr(0, insertAt)) + 1;
  const std::string broken = original.substr(0, insertAt) + "    vec3 broken = vec3(1.0) +;\n" + original.substr(insertAt);
  const fs::path brokenFile = dir_ / "broken.frag";
  std::ofstream(brokenFile) << broken;

  const fs::path out = dir_ / "x.png";
  const RunResult r = render(shader("default.vert"), brokenFile.string(), lightProbe().string(),
                             normalMap().string(), out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  const std::string location = "broken.frag:" + std::to_string(brokenLine);
  EXPECT_NE(r.output.find(location + ":"), std::string::npos)
      << "the message must point at " << location << ":\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a failed render must not write an image";
  // Nor a half-written temporary beside it.
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "normal.png" || name == "probe.png" || name == "broken.frag") << "stray file " << name;
  }
}

}  // namespace
