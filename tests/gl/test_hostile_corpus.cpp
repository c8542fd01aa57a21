// The hostile corpus (tests/corpus/, and the cases too big to keep there,
// made here): each input through `render`, as a batch job would meet it.
// For each the exit status and the words are part of the test, a failure
// writes no image, and no file of the corpus or of shaders/ changes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

struct Case {
  const char* name;
  std::vector<std::string> inputs;  // VERT FRAG LIGHTPROBE NORMALMAP, then any options
  int exitCode;
  const char* says;  // part of the output; "" for a success that need say nothing
};

std::string corpus(const std::string& p) { return test::sourcePath("tests/corpus/" + p).string(); }
std::string shipped(const std::string& p) { return test::sourcePath(p).string(); }

std::vector<std::string> pair(const std::string& vertex, const std::string& fragment) {
  return {vertex, fragment, shipped("images/lightprobe.jpg"), shipped("images/normalmap.png")};
}
std::vector<std::string> fragment(const std::string& file) { return pair(shipped("shaders/default.vert"), corpus(file)); }
std::vector<std::string> normalMap(const std::string& file) {
  return {shipped("shaders/default.vert"), shipped("shaders/phong.frag"), shipped("images/lightprobe.jpg"), corpus(file)};
}
std::vector<std::string> withOption(std::vector<std::string> base, const std::string& option, const std::string& value) {
  base.push_back(option);
  base.push_back(value);
  return base;
}
std::vector<std::string> standard() { return pair(shipped("shaders/default.vert"), shipped("shaders/phong.frag")); }

std::vector<Case> cases() {
  return {
      {"empty shader", fragment("shaders/empty.frag"), 2, "the fragment shader is empty; it needs at least a main()"},
      {"whitespace only", fragment("shaders/whitespace.frag"), 2, "whitespace.frag:3:2: error: syntax error, unexpected end of file"},
      {"binary garbage", fragment("shaders/binary.frag"), 2, "binary.frag is not GLSL text (it holds NUL bytes)"},
      {"NUL bytes", fragment("shaders/nul.frag"), 2, "nul.frag is not GLSL text (it holds NUL bytes)"},
      {"invalid UTF-8", fragment("shaders/latin1.frag"), 2, "latin1.frag is not GLSL text (it is not UTF-8 (byte 25))"},
      {"no main", fragment("shaders/no_main.frag"), 2, "error: fragment shader lacks `main'"},
      {"vertex code as fragment", fragment("shaders/vertex_as_fragment.frag"), 2,
       "vertex_as_fragment.frag:5:1: error: shader input explicit location requires"},
      {"unmatched varying", fragment("shaders/unmatched_varying.frag"), 0,
       "warning: fragment shader varying vNothingLikeThis not written by vertex shader\n"},
      {"include cycle", fragment("shaders/cycle_a.frag"), 2, "error: include cycle: "},
      {"include of a missing file", fragment("shaders/include_missing.frag"), 2,
       "include_missing.frag:2: error: cannot include \"not_there.glsl\": cannot read "},
      {"include of a directory", fragment("shaders/include_directory.frag"), 2, "a_folder.glsl: it is a directory"},
      {"empty image", normalMap("images/empty.png"), 2, "empty.png: the file is empty (0 bytes)"},
      {"truncated PNG", normalMap("images/truncated.png"), 2, "truncated.png: not a readable PNG file"},
      {"JPEG with a corrupt body", normalMap("images/corrupt_body.jpg"), 2, "corrupt_body.jpg: not a readable JPEG file"},
      {"header claiming 100000 x 100000", normalMap("images/huge_header.png"), 2,
       "its header says 100000x100000 pixels with 4 channels; images may be at most 8192 pixels on each side"},
      {"16-bit PNG", normalMap("images/sixteen_bit.png"), 0, ""},
      {"1-channel PNG", normalMap("images/grey.png"), 0, ""},
      {"2-channel PNG", normalMap("images/grey_alpha.png"), 0, ""},
      {"4-channel PNG", normalMap("images/rgba.png"), 0, ""},
      {"EXR with odd channel names", normalMap("images/odd_channels.exr"), 0, ""},
      {"preset cut short", withOption(standard(), "--preset", corpus("presets/truncated.json")), 2,
       "truncated.json:1:20: not valid JSON"},
      {"preset of wrong types", withOption(standard(), "--preset", corpus("presets/wrong_types.json")), 2,
       "wrong_types.json: shininess: expected a number, true/false or an array of them, got string"},
      {"OBJ of garbage", withOption(standard(), "--mesh", corpus("meshes/garbage.obj")), 2,
       "garbage.obj: no faces (f lines) to draw; is it a Wavefront OBJ file?"},
      {"OBJ index out of range", withOption(standard(), "--mesh", corpus("meshes/index_out_of_range.obj")), 2,
       "index_out_of_range.obj:4: position index 7 names none of the file's 3 positions"},
      {"OBJ index past any count", withOption(standard(), "--mesh", corpus("meshes/huge_index.obj")), 2,
       "huge_index.obj:6: position index 99999999999 names none of the file's 3 positions"},
  };
}

// Every file under the folders a run must not touch, with its bytes.
std::map<std::string, std::string> snapshot() {
  std::map<std::string, std::string> files;
  for (const char* dir : {"tests/corpus", "shaders", "images"}) {
    for (const auto& e : fs::recursive_directory_iterator(test::sourcePath(dir))) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      files[e.path().string()] = bytes.str();
    }
  }
  return files;
}

class HostileCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GL_CONTEXT();
    dir_ = fs::temp_directory_path() / ("ps_corpus_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  void expectCase(const std::string& name, std::vector<std::string> args, int exitCode, const std::string& says) {
    const fs::path out = dir_ / "out.png";
    fs::remove(out);
    args.insert(args.begin(), "render");
    for (const char* option : {"--size", "16x16", "--samples", "0", "--plane-quads", "8", "--out"}) args.push_back(option);
    args.push_back(out.string());
    const auto r = test::runProgram(args);
    EXPECT_EQ(r.exitCode, exitCode) << name << ":\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << name << ": expected\n  " << says << "\nin\n" << r.output;
    EXPECT_EQ(fs::exists(out), exitCode == 0) << name << (exitCode == 0 ? ": no image" : ": an image was written");
  }

  fs::path dir_;
};

TEST_F(HostileCorpus, EveryCaseFailsInWordsOrWorksAndNothingChanges) {
  const auto before = snapshot();
  for (const Case& c : cases()) expectCase(c.name, c.inputs, c.exitCode, c.says);
  EXPECT_TRUE(snapshot() == before) << "a run changed a file of the corpus, shaders/ or images/";
}

// The cases too big to keep in the repository, made here.
TEST_F(HostileCorpus, GeneratedCasesFailInWords) {
  {
    std::ofstream big(dir_ / "big.frag");
    big << "#version 330 core\nout vec4 c;\n";
    for (int i = 0; i < 105000; ++i) big << "// " << std::string(96, 'x') << "\n";
    big << "void main() { c = vec4(1.0); }\n";
  }
  expectCase("a 10 MB source", pair(shipped("shaders/default.vert"), (dir_ / "big.frag").string()), 2,
             "big.frag:83888: error: the expanded shader is larger than 8388608 bytes");
  {
    std::ofstream many(dir_ / "many.frag");
    many << "#version 330 core\nout vec4 c;\nvoid main() {\n";
    for (int i = 0; i < 20000; ++i) many << "  float a" << i << " = undefined" << i << ";\n";
    many << "  c = vec4(1.0);\n}\n";
  }
  expectCase("20,000 errors", pair(shipped("shaders/default.vert"), (dir_ / "many.frag").string()), 2,
             "many.frag:20003:17: error: `undefined19999' undeclared");
  {
    std::ofstream deep(dir_ / "deep.json");
    deep << "{\"shininess\": " << std::string(100000, '[') << std::string(100000, ']') << "}";
    std::ofstream huge(dir_ / "huge.json");
    huge << "{\"materialDiffuse\": [0.5";
    for (int i = 0; i < 300000; ++i) huge << ", 0.5";
    huge << "]}";
  }
  expectCase("a preset nested 100,000 deep", withOption(standard(), "--preset", (dir_ / "deep.json").string()), 2,
             "deep.json: shininess: expected a number, true/false or an array of them, got an array holding array");
  expectCase("a preset array of 300,001 numbers", withOption(standard(), "--preset", (dir_ / "huge.json").string()),
             2, "huge.json: materialDiffuse takes 3 values, got 300001");
}

// The command line's corpus: every option with a value out of its range, in
// each command. Each is a usage error (exit 2) that names the option and the
// value before anything is read or drawn, and no image is written.
struct OptionCase {
  std::vector<std::string> args;
  const char* says;
};

std::vector<OptionCase> optionCases(const std::string& out) {
  const std::string seq = fs::path(out).replace_filename("seq%04d.png").string();
  return {
      {{"render", "--out", out, "--size", "0x10"}, "--size: each side must be between 1 and 8192, got 0x10"},
      {{"render", "--out", out, "--size", "8193x10"}, "--size: each side must be between 1 and 8192, got 8193x10"},
      {{"render", "--out", out, "--size", "-5x10"}, "--size: expected WIDTHxHEIGHT, such as 1280x720, got '-5x10'"},
      {{"render", "--out", out, "--time", "nan"}, "--time: must be a number from -100000 to 100000, got 'nan'"},
      {{"render", "--out", out, "--time", "inf"}, "--time: must be a number from -100000 to 100000, got 'inf'"},
      {{"render", "--out", out, "--time", "1e40"}, "--time: must be a number from -100000 to 100000, got '1e40'"},
      {{"render", "--out", out, "--samples", "3"}, "--samples: '3' is not one of 0, 1, 2, 4, 8, 16"},
      {{"render", "--out", out, "--samples", "-1"}, "--samples: '-1' is not one of 0, 1, 2, 4, 8, 16"},
      {{"render", "--out", out, "--plane-quads", "0"}, "--plane-quads: Value 0 not in range 1 to 2048"},
      {{"render", "--out", out, "--plane-quads", "2049"}, "--plane-quads: Value 2049 not in range 1 to 2048"},
      {{"render", "--out", out, "--supersample", "3"}, "--supersample: '3' is not one of 1, 2, 4"},
      {{"render", "--out", out, "--bits", "12"}, "--bits: '12' is not one of 8, 16, 32"},
      {{"render", "--out", out, "--quality", "0"}, "--quality: Value 0 not in range 1 to 100"},
      {{"render", "--out", out, "--quality", "101"}, "--quality: Value 101 not in range 1 to 100"},
      {{"render", "--out", seq, "--frames", "0"}, "--frames: Value 0 not in range 1 to 1000000"},
      {{"render", "--out", seq, "--frames", "1000001"}, "--frames: Value 1000001 not in range 1 to 1000000"},
      {{"render", "--out", seq, "--frames", "2", "--fps", "0"}, "--fps: must be above 0, got '0'"},
      {{"render", "--out", seq, "--frames", "2", "--fps", "nan"}, "--fps: must be above 0, got 'nan'"},
      {{"render", "--out", out, "--readback", "maybe"}, "--readback: unknown readback 'maybe' (async, sync)"},
      {{"render", "--out", out, "--record", "partial"}, "--record: unknown record level 'partial' (relative, full, none)"},
      {{"render", "--out", out, "--mesh", "dodecahedron"}, "--mesh: unknown mesh 'dodecahedron' (plane, teapot, quad"},
      {{"render", "--out", out, "--set", "=1"}, "--set =1: the uniform name before '=' is missing"},
      {{"--window-size", "0x0"}, "--window-size: each side must be between 1 and 8192, got 0x0"},
      {{"--window-size", "100000x100"}, "--window-size: each side must be between 1 and 8192, got 100000x100"},
      {{"--samples", "5"}, "--samples: '5' is not one of 0, 1, 2, 4, 8, 16"},
      {{"--plane-quads", "0"}, "--plane-quads: Value 0 not in range 1 to 2048"},
      {{"--poll-ms", "0"}, "--poll-ms: Value 0 not in range 1 to 60000"},
      {{"--poll-ms", "100000000"}, "--poll-ms: Value 100000000 not in range 1 to 60000"},
      {{"--watchdog-ms", "10"}, "--watchdog-ms: Value 10 not in range 50 to 600000"},
      {{"--redraw-scene", "sometimes"}, "--redraw-scene: unknown redraw policy 'sometimes' (on-change, always, whole)"},
      {{"--edit", "shaders/phong.frag:0"}, "--edit shaders/phong.frag:0: lines and columns count from 1"},
      {{"--edit", "shaders/phong.frag:1:0"}, "--edit shaders/phong.frag:1:0: lines and columns count from 1"},
      {{"probe", "in.exr", out, "--size", "7"}, "--size: Value 7 not in range 8 to 8192"},
      {{"probe", "in.exr", out, "--exposure", "inf"}, "--exposure: must be a number from -64 to 64, got 'inf'"},
      {{"normalmap", out, "--size", "8193"}, "--size: Value 8193 not in range 8 to 8192"},
  };
}

TEST_F(HostileCorpus, EveryOptionOutOfItsRangeIsAUsageErrorInWords) {
  const fs::path out = dir_ / "out.png";
  for (const OptionCase& c : optionCases(out.string())) {
    std::string line;
    for (const auto& a : c.args) line += " " + a;
    const auto r = test::runProgram(c.args);
    EXPECT_EQ(r.exitCode, 2) << line << ":\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << line << ": expected\n  " << c.says << "\nin\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << line << ": an image was written";
  }
}

// Permissions do not bite root, and CI runs as root: the case runs the
// program as nobody (setpriv, from util-linux, which every Debian has).
TEST_F(HostileCorpus, AShaderWithoutReadPermissionIsNamedAndNothingIsWritten) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to run the program as another user";
  const fs::path frag = dir_ / "secret.frag";
  { std::ofstream(frag) << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"; }
  fs::permissions(frag, fs::perms::none);
  fs::permissions(dir_, fs::perms::all);
  const fs::path out = dir_ / "out.png";
  std::vector<std::string> args = pair(shipped("shaders/default.vert"), frag.string());
  args.insert(args.begin(), "render");
  for (const char* option : {"--size", "16x16", "--samples", "0", "--out"}) args.push_back(option);
  args.push_back(out.string());
  const auto r = test::runProgramWrapped("setpriv --reuid=65534 --regid=65534 --clear-groups --", args);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("cannot read " + frag.string() + ": Permission denied"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// A shader path that names a folder, as when a file was replaced by one.
TEST_F(HostileCorpus, AShaderThatIsAFolderIsNamed) {
  fs::create_directories(dir_ / "shader.frag");
  expectCase("a folder as the fragment shader", pair(shipped("shaders/default.vert"), (dir_ / "shader.frag").string()),
             2, "shader.frag is a directory, not a file");
}

}  // namespace
