// live::expandIncludes: `#include "file"` for shaders, with in-memory files.
#include "shader/shader_source.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ps::live {
// For EXPECT_EQ on vectors of them (found by argument-dependent lookup).
bool operator==(const SourceLine& a, const SourceLine& b) { return a.string == b.string && a.line == b.line; }
void PrintTo(const SourceLine& l, std::ostream* os) { *os << "{" << l.string << ", " << l.line << "}"; }
}  // namespace ps::live

namespace {

using ps::Result;
using ps::live::Diagnostic;
using ps::live::ExpandedSource;
using ps::live::expandIncludes;
using ps::live::expandIncludesInText;
using ps::live::IncludeLimits;
using ps::live::lineDirective;
using ps::live::lineDirectiveNamesNextLine;
using ps::live::mapDiagnostics;
using ps::live::Severity;
using ps::live::SourceLine;

using Files = std::map<std::string, std::string>;

// Reads from `files`, counting the reads of each path.
struct MemoryFs {
  Files files;
  std::map<std::string, int> reads;

  ps::live::FileReader reader() {
    return [this](const std::filesystem::path& p) -> Result<std::string> {
      const std::string key = p.generic_string();
      ++reads[key];
      auto it = files.find(key);
      if (it == files.end()) return ps::fail("no such file: " + key);
      return it->second;
    };
  }
};

Result<ExpandedSource> expand(const Files& files, const std::string& root, const IncludeLimits& limits = {}) {
  MemoryFs fs{files, {}};
  return expandIncludes(root, fs.reader(), limits);
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string joined(const ExpandedSource& e) {
  std::string all;
  for (const auto& s : e.strings) all += s;
  return all;
}

// Plays the driver: walks the expanded text line by line as the GLSL spec
// says a compiler numbers it, obeying `#line L S` the way `version` reads
// it, and checks that every line gets the number it has in the joined text
// (the number mapDiagnostics expects) and the source string it is in.
void expectDriverNumbering(const ExpandedSource& e, int version, bool es = false) {
  int line = 1;
  int source = 0;
  int global = 0;
  for (std::size_t s = 0; s < e.strings.size(); ++s) {
    for (const std::string& text : splitLines(e.strings[s])) {
      ++global;
      ASSERT_EQ(line, global) << "string " << s << ": \"" << text << "\"";
      int l = 0, src = 0;
      if (std::sscanf(text.c_str(), "#line %d %d", &l, &src) == 2) {
        line = lineDirectiveNamesNextLine(version, es) ? l : l + 1;
        source = src;
      } else {
        ASSERT_EQ(source, int(s)) << "string " << s << ": \"" << text << "\"";
        ++line;
      }
    }
  }
  EXPECT_EQ(std::size_t(global), e.lines.size());
}

// The lines of `file` as the expanded text has them, in order.
std::vector<std::pair<int, std::string>> linesOf(const ExpandedSource& e, const std::string& file) {
  std::vector<std::pair<int, std::string>> out;
  const auto all = splitLines(joined(e));
  for (std::size_t i = 0; i < e.lines.size() && i < all.size(); ++i) {
    if (e.lines[i].line != 0 && e.stringFiles[e.lines[i].string] == file) out.push_back({e.lines[i].line, all[i]});
  }
  return out;
}

// The line of the expanded text that holds line `line` of `file`.
int globalLine(const ExpandedSource& e, const std::string& file, int line) {
  for (std::size_t i = 0; i < e.lines.size(); ++i) {
    if (e.lines[i].line == line && e.stringFiles[e.lines[i].string] == file) return int(i) + 1;
  }
  return 0;
}

// ---- the #line rule ----

TEST(ShaderSourceLineDirective, NextLineBeforeAndFromGlsl330) {
  // GLSL 1.10-1.50: the line after `#line L` is L + 1; 3.30 and later, and
  // GLSL ES: it is L.
  for (int v : {110, 120, 130, 140, 150}) {
    EXPECT_FALSE(lineDirectiveNamesNextLine(v, false)) << v;
    EXPECT_EQ(lineDirective(10, 2, v, false), "#line 9 2\n") << v;
  }
  for (int v : {330, 400, 410, 450, 460}) {
    EXPECT_TRUE(lineDirectiveNamesNextLine(v, false)) << v;
    EXPECT_EQ(lineDirective(10, 2, v, false), "#line 10 2\n") << v;
  }
  EXPECT_TRUE(lineDirectiveNamesNextLine(100, true));
  EXPECT_TRUE(lineDirectiveNamesNextLine(300, true));
  EXPECT_EQ(lineDirective(1, 1, 150, false), "#line 0 1\n");
}

// ---- expansion ----

TEST(ShaderSource, NoIncludesIsTheFileAsOneString) {
  auto e = expand({{"a.frag", "#version 330 core\nvoid main() {}\n"}}, "a.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->strings, std::vector<std::string>{"#version 330 core\nvoid main() {}\n"});
  EXPECT_EQ(e->stringFiles, std::vector<std::string>{"a.frag"});
  ASSERT_EQ(e->dependencies.size(), 1u);
  EXPECT_EQ(e->dependencies[0], "a.frag");
  EXPECT_EQ(e->lines, (std::vector<SourceLine>{{0, 1}, {0, 2}}));
  EXPECT_EQ(e->glslVersion, 330);
  EXPECT_FALSE(e->glslEs);
}

Files nestedFiles(const std::string& version) {
  return {
      {"shaders/main.frag", "#version " + version + "\n#include \"lib/a.glsl\"\nvoid main() {}\n"},
      {"shaders/lib/a.glsl", "// a\n#include \"b.glsl\"\nfloat a() { return b(); }\n"},
      {"shaders/lib/b.glsl", "float b() { return 1.0; }\n"},
  };
}

TEST(ShaderSource, NestedIncludes330) {
  auto e = expand(nestedFiles("330 core"), "shaders/main.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->strings, (std::vector<std::string>{
                            "#version 330 core\n\n",                    // lines 1-2
                            "#line 4 1\n// a\n\n",                      // 3-5
                            "#line 7 2\nfloat b() { return 1.0; }\n",   // 6-7
                            "#line 9 3\nfloat a() { return b(); }\n",   // 8-9
                            "#line 11 4\nvoid main() {}\n",             // 10-11
                        }));
  EXPECT_EQ(e->stringFiles, (std::vector<std::string>{"shaders/main.frag", "shaders/lib/a.glsl", "shaders/lib/b.glsl",
                                                      "shaders/lib/a.glsl", "shaders/main.frag"}));
  EXPECT_EQ(e->dependencies, (std::vector<std::filesystem::path>{"shaders/main.frag", "shaders/lib/a.glsl",
                                                                 "shaders/lib/b.glsl"}));
  EXPECT_EQ(e->lines, (std::vector<SourceLine>{
                          {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {3, 0}, {3, 3}, {4, 0}, {4, 3}}));
  EXPECT_EQ(e->glslVersion, 330);
  expectDriverNumbering(*e, 330);
}

TEST(ShaderSource, NestedIncludes150UseTheOlderLineRule) {
  auto e = expand(nestedFiles("150 core"), "shaders/main.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->strings, (std::vector<std::string>{
                            "#version 150 core\n\n",
                            "#line 3 1\n// a\n\n",
                            "#line 6 2\nfloat b() { return 1.0; }\n",
                            "#line 8 3\nfloat a() { return b(); }\n",
                            "#line 10 4\nvoid main() {}\n",
                        }));
  EXPECT_EQ(e->glslVersion, 150);
  expectDriverNumbering(*e, 150);
}

TEST(ShaderSource, DriverNumberingHoldsForEveryVersion) {
  for (const char* v : {"110", "120", "130", "140", "150 core", "330 core", "410 core", "450", "300 es", "100"}) {
    auto e = expand(nestedFiles(v), "shaders/main.frag");
    ASSERT_TRUE(e.ok()) << e.error();
    SCOPED_TRACE(v);
    expectDriverNumbering(*e, e->glslVersion, e->glslEs);
  }
}

TEST(ShaderSource, VersionIsRead) {
  struct Case {
    std::string text;
    int version;
    bool es;
  };
  for (const Case& c : std::vector<Case>{{"#version 330 core\n", 330, false},
                                         {"  #  version   410\n", 410, false},
                                         {"#version 300 es\n", 300, true},
                                         {"#version 100\n", 100, true},
                                         {"// header\n/* more\n   header */\n\n#version 450 core\n", 450, false},
                                         {"void main() {}\n", 110, false},
                                         {"", 110, false}}) {
    auto e = expand({{"a.frag", c.text}}, "a.frag");
    ASSERT_TRUE(e.ok()) << e.error();
    EXPECT_EQ(e->glslVersion, c.version) << c.text;
    EXPECT_EQ(e->glslEs, c.es) << c.text;
  }
}

TEST(ShaderSource, VersionStaysFirst) {
  auto e = expand({{"a.frag", "// comment first\n#version 330 core\n#include \"b.glsl\"\n"}, {"b.glsl", "int b;\n"}},
                  "a.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  ASSERT_FALSE(e->strings.empty());
  EXPECT_EQ(e->strings[0].rfind("// comment first\n#version 330 core\n", 0), 0u) << e->strings[0];
  EXPECT_EQ(e->strings[1], "#line 5 1\nint b;\n");
}

TEST(ShaderSource, IncludeOnTheFirstLine) {
  auto e = expand({{"a.frag", "#include \"b.glsl\"\nvoid main() {}\n"}, {"b.glsl", "int b;\n"}}, "a.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->glslVersion, 110);  // no #version: GLSL 1.10, the older rule
  EXPECT_EQ(e->strings, (std::vector<std::string>{"\n", "#line 2 1\nint b;\n", "#line 4 2\nvoid main() {}\n"}));
  expectDriverNumbering(*e, 110);
}

TEST(ShaderSource, EveryLineOfEveryFileOnceAndInOrder) {
  const Files files = {
      {"m.frag", "#version 330 core\n#include \"a.glsl\"\nint m1;\n#include \"b.glsl\"\n#include \"a.glsl\"\nint m2;\n"},
      {"a.glsl", "int a1;\n\nint a2;\n"},
      {"b.glsl", "#include \"a.glsl\"\nint b1;\n#include \"a.glsl\"\n"},
  };
  auto e = expand(files, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  auto m = linesOf(*e, "m.frag");
  EXPECT_EQ(m, (std::vector<std::pair<int, std::string>>{
                   {1, "#version 330 core"}, {2, ""}, {3, "int m1;"}, {4, ""}, {5, ""}, {6, "int m2;"}}));
  auto b = linesOf(*e, "b.glsl");
  EXPECT_EQ(b, (std::vector<std::pair<int, std::string>>{{1, ""}, {2, "int b1;"}, {3, ""}}));
  // a.glsl appears four times over, whole each time.
  auto a = linesOf(*e, "a.glsl");
  ASSERT_EQ(a.size(), 12u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, int(i % 3) + 1);
    EXPECT_EQ(a[i].second, i % 3 == 1 ? "" : (i % 3 == 0 ? "int a1;" : "int a2;"));
  }
  EXPECT_EQ(e->dependencies, (std::vector<std::filesystem::path>{"m.frag", "a.glsl", "b.glsl"}));
  expectDriverNumbering(*e, 330);
}

TEST(ShaderSource, SameFileTwiceIsReadOnce) {
  MemoryFs fs{{{"m.frag", "#include \"a.glsl\"\n#include \"a.glsl\"\n"}, {"a.glsl", "int a;\n"}}, {}};
  auto e = expandIncludes("m.frag", fs.reader());
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(fs.reads["a.glsl"], 1);
  EXPECT_EQ(e->stringFiles, (std::vector<std::string>{"m.frag", "a.glsl", "m.frag", "a.glsl"}));
  EXPECT_EQ(e->dependencies.size(), 2u);
}

TEST(ShaderSource, PathsAreRelativeToTheIncludingFile) {
  const Files files = {
      {"shaders/main.frag", "#include \"lib/a.glsl\"\n"},
      {"shaders/lib/a.glsl", "#include \"../common/b.glsl\"\n#include \"./c.glsl\"\n"},
      {"shaders/common/b.glsl", "int b;\n"},
      {"shaders/lib/c.glsl", "int c;\n"},
  };
  auto e = expand(files, "shaders/main.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->dependencies, (std::vector<std::filesystem::path>{"shaders/main.frag", "shaders/lib/a.glsl",
                                                                 "shaders/common/b.glsl", "shaders/lib/c.glsl"}));
  EXPECT_EQ(e->stringFiles, (std::vector<std::string>{"shaders/main.frag", "shaders/lib/a.glsl", "shaders/common/b.glsl",
                                                      "shaders/lib/a.glsl", "shaders/lib/c.glsl"}));
}

TEST(ShaderSource, RootNameIsKeptAsGiven) {
  auto e = expand({{"./shaders/m.frag", "#include \"a.glsl\"\nint m;\n"}, {"shaders/a.glsl", "int a;\n"}},
                  "./shaders/m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->stringFiles.front(), "./shaders/m.frag");
  EXPECT_EQ(e->stringFiles[1], "shaders/a.glsl");
  EXPECT_EQ(e->dependencies.front(), "./shaders/m.frag");
}

TEST(ShaderSource, EmptyIncludedFileIsADependencyButNoString) {
  auto e = expand({{"m.frag", "int m;\n#include \"empty.glsl\"\nint n;\n"}, {"empty.glsl", ""}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->stringFiles, (std::vector<std::string>{"m.frag", "m.frag"}));
  EXPECT_EQ(e->dependencies, (std::vector<std::filesystem::path>{"m.frag", "empty.glsl"}));
  expectDriverNumbering(*e, 110);
}

TEST(ShaderSource, FileEndingInAnIncludeLeavesNoEmptyString) {
  auto e = expand({{"m.frag", "int m;\n#include \"a.glsl\""}, {"a.glsl", "int a;"}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->strings, (std::vector<std::string>{"int m;\n\n", "#line 3 1\nint a;\n"}));
}

TEST(ShaderSource, MissingFinalNewlineIsAdded) {
  auto e = expand({{"m.frag", "#version 330 core\n#include \"a.glsl\"\nint m;"}, {"a.glsl", "int a;"}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  for (const auto& s : e->strings) EXPECT_EQ(s.back(), '\n') << s;
  expectDriverNumbering(*e, 330);
}

TEST(ShaderSource, CrlfAndCrLineEndings) {
  const Files files = {
      {"m.frag", "#version 330 core\r\n// x\r\n#include \"a.glsl\"\r\nint m;\r\n"},
      {"a.glsl", "int a1;\rint a2;\r#include \"b.glsl\"\rint a3;\r"},  // old Mac
      {"b.glsl", "int b1;\r\n\r\nint b2;"},
  };
  auto e = expand(files, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  for (const auto& s : e->strings) EXPECT_EQ(s.find('\r'), std::string::npos) << s;
  EXPECT_EQ(linesOf(*e, "m.frag"),
            (std::vector<std::pair<int, std::string>>{{1, "#version 330 core"}, {2, "// x"}, {3, ""}, {4, "int m;"}}));
  EXPECT_EQ(linesOf(*e, "a.glsl"),
            (std::vector<std::pair<int, std::string>>{{1, "int a1;"}, {2, "int a2;"}, {3, ""}, {4, "int a3;"}}));
  EXPECT_EQ(linesOf(*e, "b.glsl"), (std::vector<std::pair<int, std::string>>{{1, "int b1;"}, {2, ""}, {3, "int b2;"}}));
  expectDriverNumbering(*e, 330);
}

TEST(ShaderSource, IncludeSpellings) {
  for (const std::string line : {"#include \"a.glsl\"", "   #include \"a.glsl\"", "\t#\tinclude\t\"a.glsl\"\t",
                                 "# include \"a.glsl\"", "#include\"a.glsl\"", "#include \"a.glsl\" // why",
                                 "#include \"a.glsl\" /* why */", "#include \"a.glsl\" /* a */ /* b */ // c"}) {
    auto e = expand({{"m.frag", "int m;\n" + line + "\n"}, {"a.glsl", "int a;\n"}}, "m.frag");
    ASSERT_TRUE(e.ok()) << line << ": " << e.error();
    EXPECT_EQ(e->dependencies.size(), 2u) << line;
  }
}

TEST(ShaderSource, OtherDirectivesPassThrough) {
  // "#includes" is not "#include": the driver will say what it thinks.
  auto e = expand({{"m.frag", "#includes \"a.glsl\"\n#define include 1\n"}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->strings, std::vector<std::string>{"#includes \"a.glsl\"\n#define include 1\n"});
}

// ---- errors ----

TEST(ShaderSource, MalformedIncludes) {
  for (const std::string line :
       {"#include <a.glsl>", "#include", "#include   ", "#include a.glsl", "#include \"a.glsl", "#include \"\"",
        "#include \"a.glsl\" junk", "#include \"a.glsl\" \"b.glsl\"", "#include \"a.glsl\" /* open",
        "#include 'a.glsl'"}) {
    auto e = expand({{"shaders/phong.frag", "#version 330 core\n\n" + line + "\n"}, {"shaders/a.glsl", ""}},
                    "shaders/phong.frag");
    ASSERT_FALSE(e.ok()) << line;
    EXPECT_EQ(e.error(), "shaders/phong.frag:3: #include expects \"file\"") << line;
  }
}

TEST(ShaderSource, MalformedIncludeInAnIncludedFileNamesThatFile) {
  auto e = expand({{"m.frag", "#include \"lib/a.glsl\"\n"}, {"lib/a.glsl", "int a;\n  #include <b>\n"}}, "m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "lib/a.glsl:2: #include expects \"file\"");
}

TEST(ShaderSource, MissingInclude) {
  auto e = expand({{"shaders/m.frag", "#version 330 core\nint m;\n#include \"lib/nope.glsl\"\n"}}, "shaders/m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "shaders/m.frag:3: cannot include \"lib/nope.glsl\": no such file: shaders/lib/nope.glsl");
}

TEST(ShaderSource, MissingNestedIncludeNamesTheIncludingFile) {
  auto e = expand({{"m.frag", "#include \"a.glsl\"\n"}, {"a.glsl", "\n\n#include \"b.glsl\"\n"}}, "m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "a.glsl:3: cannot include \"b.glsl\": no such file: b.glsl");
}

TEST(ShaderSource, MissingRootIsTheReadersMessage) {
  auto e = expand({}, "shaders/m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "no such file: shaders/m.frag");
}

TEST(ShaderSource, SelfInclude) {
  auto e = expand({{"m.frag", "#include \"a.glsl\"\n"}, {"a.glsl", "int a;\n#include \"a.glsl\"\n"}}, "m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "include cycle: a.glsl -> a.glsl (a.glsl line 2)");
}

TEST(ShaderSource, RootIncludingItself) {
  auto e = expand({{"shaders/m.frag", "#include \"../shaders/m.frag\"\n"}}, "shaders/m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "include cycle: shaders/m.frag -> shaders/m.frag (shaders/m.frag line 1)");
}

TEST(ShaderSource, TwoCycle) {
  auto e = expand({{"m.frag", "#include \"a.glsl\"\n"},
                   {"a.glsl", "// a\n#include \"b.glsl\"\n"},
                   {"b.glsl", "#include \"a.glsl\"\n"}},
                  "m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "include cycle: a.glsl -> b.glsl -> a.glsl (b.glsl line 1)");
}

TEST(ShaderSource, ThreeCycleThroughDirectories) {
  auto e = expand({{"s/m.frag", "#include \"lib/a.glsl\"\n"},
                   {"s/lib/a.glsl", "#include \"../b.glsl\"\n"},
                   {"s/b.glsl", "\n#include \"c/c.glsl\"\n"},
                   {"s/c/c.glsl", "\n\n\n#include \"../lib/a.glsl\"\n"}},
                  "s/m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "include cycle: s/lib/a.glsl -> s/b.glsl -> s/c/c.glsl -> s/lib/a.glsl (s/c/c.glsl line 4)");
}

TEST(ShaderSource, DepthCap) {
  // f0 includes f1 includes f2 ...: depth d is file f<d>.
  Files files;
  for (int i = 0; i < 40; ++i) files["f" + std::to_string(i) + ".glsl"] = "#include \"f" + std::to_string(i + 1) + ".glsl\"\n";
  files["f40.glsl"] = "int last;\n";
  auto e = expand(files, "f0.glsl");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().rfind("f32.glsl:1: includes nested deeper than 32 levels: f0.glsl -> f1.glsl -> ", 0), 0u)
      << e.error();
  EXPECT_NE(e.error().find("-> f32.glsl -> f33.glsl"), std::string::npos) << e.error();

  IncludeLimits limits;
  limits.maxDepth = 40;
  EXPECT_TRUE(expand(files, "f0.glsl", limits).ok());
  limits.maxDepth = 39;
  EXPECT_FALSE(expand(files, "f0.glsl", limits).ok());
}

TEST(ShaderSource, SizeCap) {
  IncludeLimits limits;
  limits.maxTotalBytes = 64;
  auto e = expand({{"m.frag", "int m;\n#include \"big.glsl\"\n"}, {"big.glsl", std::string(100, 'x') + "\n"}},
                  "m.frag", limits);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "big.glsl:1: the expanded shader is larger than 64 bytes");
}

TEST(ShaderSource, StringCap) {
  IncludeLimits limits;
  limits.maxStrings = 3;
  auto e = expand({{"m.frag", "#include \"a.glsl\"\n#include \"a.glsl\"\n"}, {"a.glsl", "int a;\n"}}, "m.frag", limits);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "a.glsl:1: the expanded shader has more than 3 source strings");
}

TEST(ShaderSource, IncludeExplosionStopsAtACap) {
  // Each file includes the next twice: 2^30 copies without a cap.
  Files files;
  for (int i = 0; i < 30; ++i) {
    const std::string next = "#include \"f" + std::to_string(i + 1) + ".glsl\"\n";
    files["f" + std::to_string(i) + ".glsl"] = next + next;
  }
  files["f30.glsl"] = "int x;\n";
  auto e = expand(files, "f0.glsl");
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().find("more than 4096 source strings"), std::string::npos) << e.error();
}

TEST(ShaderSource, VersionInAnIncludedFile) {
  auto e = expand({{"m.frag", "#version 330 core\n#include \"a.glsl\"\n"}, {"a.glsl", "// a\n#version 330 core\n"}},
                  "m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "a.glsl:2: #version belongs in the root shader only");
}

TEST(ShaderSource, VersionAfterAnInclude) {
  auto e = expand({{"m.frag", "#include \"a.glsl\"\n#version 330 core\n"}, {"a.glsl", "int a;\n"}}, "m.frag");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "m.frag:2: #version must come before any #include");
}

// ---- comments ----

TEST(ShaderSource, IncludesInCommentsAreIgnored) {
  const std::string root =
      "#version 330 core\n"
      "// #include \"nope1.glsl\"\n"
      "/* #include \"nope2.glsl\" */\n"
      "/*\n"
      "#include \"nope3.glsl\"\n"
      "   #include \"nope4.glsl\"\n"
      "*/\n"
      "int x; /* starts here\n"
      "#include \"nope5.glsl\"\n"
      "ends here */ int y;\n"
      "int z; // #include \"nope6.glsl\"\n"
      "/* one */ /* two\n"
      "#include \"nope7.glsl\"\n"
      "*/\n"
      "#include \"yes.glsl\"\n";
  auto e = expand({{"m.frag", root}, {"yes.glsl", "int yes;\n"}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->dependencies, (std::vector<std::filesystem::path>{"m.frag", "yes.glsl"}));
  // The commented lines are passed on as they are.
  EXPECT_NE(e->strings[0].find("#include \"nope5.glsl\"\n"), std::string::npos);
  expectDriverNumbering(*e, 330);
}

TEST(ShaderSource, CommentStateCarriesThroughDirectiveLines) {
  // A block comment opened on a directive line hides the include below.
  auto e = expand({{"m.frag", "#define X 1 /* opens\n#include \"nope.glsl\"\n*/\n"}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(e->dependencies.size(), 1u);
}

// ---- conditionals ----

TEST(ShaderSource, LineIsRestatedAfterAGroupHoldingAnInclude) {
  // If NOT_DEFINED is undefined, the #line that starts the piece after the
  // include is in a skipped group: the one after #endif is what counts.
  auto e = expand({{"m.frag", "#version 330 core\n#ifdef NOT_DEFINED\n#include \"a.glsl\"\n#endif\nint m;\n"},
                   {"a.glsl", "int a;\n"}},
                  "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  ASSERT_EQ(e->strings.size(), 3u);
  EXPECT_EQ(e->strings[2], "#line 7 2\n#endif\n#line 9 2\nint m;\n");
  expectDriverNumbering(*e, 330);
}

TEST(ShaderSource, LineIsRestatedAfterElseElifAndOuterEndif) {
  const std::string root =
      "#version 150\n"        // 1
      "#if A\n"               // 2
      "#if B\n"               // 3
      "#include \"a.glsl\"\n" // 4
      "#elif C\n"             // 5
      "int c;\n"              // 6
      "#else\n"               // 7
      "int d;\n"              // 8
      "#endif\n"              // 9
      "int e;\n"              // 10
      "#endif\n"              // 11
      "#if D\n"               // 12
      "#endif\n"              // 13
      "int f;\n";             // 14
  auto e = expand({{"m.frag", root}, {"a.glsl", "int a;\n"}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  const std::string after = e->strings.back();
  int directives = 0;
  for (const auto& l : splitLines(after)) directives += l.rfind("#line", 0) == 0;
  // The piece's own, then after #elif, #else, the inner #endif and the
  // outer #endif; none after the group with no include in it.
  EXPECT_EQ(directives, 5) << after;
  EXPECT_EQ(linesOf(*e, "m.frag").size(), 14u);
  expectDriverNumbering(*e, 150);
}

// ---- text in hand ----

TEST(ShaderSource, TextInHand) {
  MemoryFs fs{{{"shaders/lib/a.glsl", "int a;\n"}}, {}};
  auto e = expandIncludesInText("#version 330 core\n#include \"lib/a.glsl\"\n", "shaders/edited.frag", fs.reader());
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(fs.reads.count("shaders/edited.frag"), 0u);
  EXPECT_EQ(e->stringFiles, (std::vector<std::string>{"shaders/edited.frag", "shaders/lib/a.glsl"}));
  EXPECT_EQ(e->dependencies.front(), "shaders/edited.frag");
}

// ---- mapping diagnostics back ----

TEST(ShaderSourceMapping, LinesOfTheExpandedTextGoBackToTheirFiles) {
  auto e = expand(nestedFiles("330 core"), "shaders/main.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  // The driver reports lines of the expanded text, and maybe a wrong
  // source string number (Mesa says 0): the line decides.
  const std::vector<Diagnostic> in = {
      {Severity::Error, "shaders/main.frag", 7, 3, "in b"},   // 7 is b.glsl:1
      {Severity::Warning, "", 9, 0, "in a"},                  // 9 is a.glsl:3
      {Severity::Error, "shaders/main.frag", 1, 1, "root"},   // 1 is main.frag:1
      {Severity::Error, "shaders/lib/a.glsl", 11, 0, "main"}, // 11 is main.frag:3
      {Severity::Error, "shaders/main.frag", 6, 0, "on a directive"},  // #line: the line after it
      {Severity::Error, "shaders/main.frag", 40, 0, "past the end"},   // the last line
      {Severity::Note, "", 0, 0, "no line"},
      {Severity::Error, "shaders/main.frag", 0, 0, "no line, a file"},
  };
  const auto out = mapDiagnostics(in, *e);
  ASSERT_EQ(out.size(), in.size());
  auto at = [&](std::size_t i) { return out[i].file + ":" + std::to_string(out[i].line); };
  EXPECT_EQ(at(0), "shaders/lib/b.glsl:1");
  EXPECT_EQ(out[0].column, 3);
  EXPECT_EQ(out[0].message, "in b");
  EXPECT_EQ(at(1), "shaders/lib/a.glsl:3");
  EXPECT_EQ(out[1].severity, Severity::Warning);
  EXPECT_EQ(at(2), "shaders/main.frag:1");
  EXPECT_EQ(at(3), "shaders/main.frag:3");
  EXPECT_EQ(at(4), "shaders/lib/b.glsl:1");
  EXPECT_EQ(at(5), "shaders/main.frag:3");
  EXPECT_EQ(at(6), ":0");
  EXPECT_EQ(at(7), "shaders/main.frag:0");
}

TEST(ShaderSourceMapping, EveryLineOfEveryFileMapsToItself) {
  const Files files = {
      {"m.frag", "#version 150\n#include \"a.glsl\"\nint m1;\n#ifdef X\n#include \"b.glsl\"\n#endif\nint m2;\n"},
      {"a.glsl", "int a1;\n#include \"b.glsl\"\nint a2;\n"},
      {"b.glsl", "int b1;\nint b2;\n"},
  };
  auto e = expand(files, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  for (const auto& [file, text] : files) {
    const int count = int(splitLines(text).size());
    for (int line = 1; line <= count; ++line) {
      const int g = globalLine(*e, file, line);
      ASSERT_GT(g, 0) << file << ":" << line;
      const auto out = mapDiagnostics({{Severity::Error, "whatever", g, 0, "x"}}, *e);
      EXPECT_EQ(out[0].file, file);
      EXPECT_EQ(out[0].line, line);
    }
  }
}

TEST(ShaderSourceMapping, EmptyExpansionLeavesDiagnosticsAlone) {
  auto e = expand({{"m.frag", ""}}, "m.frag");
  ASSERT_TRUE(e.ok()) << e.error();
  const auto out = mapDiagnostics({{Severity::Error, "m.frag", 3, 0, "x"}}, *e);
  EXPECT_EQ(out[0].file, "m.frag");
  EXPECT_EQ(out[0].line, 3);
}

}  // namespace
