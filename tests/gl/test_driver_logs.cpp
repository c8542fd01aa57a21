// Real compile logs from the driver in hand (llvmpipe on a machine without a
// GPU): what `#line L S` means to it for each GLSL version it accepts, and
// that shaders split by live::expandIncludes get their errors and warnings
// placed in the right file and line by parseDriverLog(log, stringFiles).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gl/shader.h"
#include "gl_fixture.h"
#include "shader/diagnostics.h"
#include "shader/shader_source.h"

namespace {

using namespace ps;
using live::Diagnostic;
using live::Severity;
using test::GlTest;

constexpr int kCandidateVersions[] = {110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460};

std::string versionLine(int version) {
  return "#version " + std::to_string(version) + (version >= 150 ? " core" : "");
}

// Declares the fragment output in one line whatever the version, so that
// the shaders below have the same line numbers for every version.
std::string outputLine(int version) {
  return version >= 130 ? "out vec4 fragColor;" : "#define fragColor gl_FragColor";
}

gl::Shader::Compiled compileFragment(const std::vector<std::string>& strings) {
  return gl::Shader::compile(GL_FRAGMENT_SHADER, strings);
}

bool versionAccepted(int version) {
  return compileFragment({versionLine(version) + "\n" + outputLine(version) +
                          "\nvoid main() { fragColor = vec4(1.0); }\n"})
      .ok();
}

const std::vector<int>& acceptedVersions() {
  static const std::vector<int> versions = [] {
    std::vector<int> out;
    for (int v : kCandidateVersions) {
      if (versionAccepted(v)) out.push_back(v);
    }
    return out;
  }();
  return versions;
}

std::string describeDiagnostics(const std::vector<Diagnostic>& all) {
  std::string s;
  for (const auto& d : all) s += "  " + live::formatDiagnostic(d) + "\n";
  return s;
}

std::string describeStrings(const live::ExpandedSource& e) {
  std::ostringstream s;
  for (std::size_t i = 0; i < e.strings.size(); ++i) {
    s << "---- string " << i << " (" << e.stringFiles[i] << ")\n" << e.strings[i];
  }
  return s.str();
}

// Mesa keeps a disk cache of shaders that compiled, and for a source it has
// seen compile is skipped and the log is empty: no warnings. A comment line
// no run has used before, at the very end, makes each compile a real one
// without moving any line.
std::vector<std::string> uncached(std::vector<std::string> strings) {
  static long counter = 0;
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  strings.back() += "// run " + std::to_string(now) + "." + std::to_string(++counter) + "\n";
  return strings;
}

// ---- what #line means to this driver ----

// The line after `#line 10 1` is line 10 (GLSL >= 3.30) or 11 (before), by
// the spec; the driver must agree for every version it accepts, since
// lineDirective() is what expandIncludes emits.
class DriverLog : public GlTest {};

TEST_F(DriverLog, LineDirectiveRuleMatchesEveryAcceptedVersion) {
  const auto& versions = acceptedVersions();
  ASSERT_FALSE(versions.empty()) << "the context accepts none of the GLSL versions tried";
  EXPECT_NE(std::find(versions.begin(), versions.end(), 330), versions.end()) << "a 3.3 core context must take 330";
  EXPECT_NE(std::find(versions.begin(), versions.end(), 150), versions.end()) << "a 3.3 core context must take 150";
  std::string seen;
  for (int v : versions) {
    // String 1's first line after the directive holds the error.
    const std::vector<std::string> strings = {versionLine(v) + "\n" + outputLine(v) + "\n",
                                              "#line 10 1\nvoid main() { fragColor = vec4(probeUndeclared); }\n"};
    const auto compiled = compileFragment(strings);
    EXPECT_FALSE(compiled.ok()) << v;
    const auto diagnostics = live::parseDriverLog(compiled.log, {"zero", "one"});
    const auto error = std::find_if(diagnostics.begin(), diagnostics.end(),
                                    [](const Diagnostic& d) { return d.severity == Severity::Error && d.line > 0; });
    ASSERT_NE(error, diagnostics.end()) << "GLSL " << v << " gave no located error:\n" << compiled.log;
    // The file is not checked: Mesa reports source string 0 for this error
    // whatever #line said (see SourceStringNumbers below).
    const int expected = live::lineDirectiveNamesNextLine(v, false) ? 10 : 11;
    EXPECT_EQ(error->line, expected) << "GLSL " << v << ": the line after #line 10 was reported as " << error->line
                                     << "\n" << compiled.log;
    seen += " " + std::to_string(v) + "->" + std::to_string(error->line);
  }
  std::cout << "[ info ] line after `#line 10 1`, by #version:" << seen << "\n";
}

// ---- expanded shaders ----

using Files = std::map<std::string, std::string>;

live::FileReader readerFor(const Files& files) {
  return [&files](const std::filesystem::path& p) -> Result<std::string> {
    auto it = files.find(p.generic_string());
    if (it == files.end()) return fail("no such file: " + p.generic_string());
    return it->second;
  };
}

struct Expected {
  Severity severity;
  std::string file;
  int line;
};

class DriverLogIncludes : public GlTest, public ::testing::WithParamInterface<int> {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    const auto& versions = acceptedVersions();
    if (std::find(versions.begin(), versions.end(), GetParam()) == versions.end()) {
      if (GetParam() == 150 || GetParam() == 330) FAIL() << "a 3.3 core context must accept GLSL " << GetParam();
      GTEST_SKIP() << "this context does not accept #version " << GetParam();
    }
  }

  int version() const { return GetParam(); }
  std::string head() const { return versionLine(version()) + "\n" + outputLine(version()) + "\n"; }

  // Expands root from files, compiles it, and checks that the diagnostics
  // parseExpandedLog finds in the log are at exactly the expected places:
  // every expected one is there, and every located one is at one of them
  // (a driver may add follow-on errors on the same line). When errors are
  // expected the compile must fail, otherwise it must succeed.
  void check(const Files& files, const std::string& root, const std::vector<Expected>& expected) {
    auto expanded = live::expandIncludes(root, readerFor(files));
    ASSERT_TRUE(expanded.ok()) << expanded.error();
    const auto compiled = compileFragment(uncached(expanded->strings));
    const auto diagnostics = live::parseExpandedLog(compiled.log, *expanded);
    const bool wantError = std::any_of(expected.begin(), expected.end(),
                                       [](const Expected& e) { return e.severity == Severity::Error; });
    const std::string context = "GLSL " + std::to_string(version()) + "\nparsed:\n" + describeDiagnostics(diagnostics) +
                                "raw log:\n" + compiled.log + "\nsource strings:\n" + describeStrings(*expanded);
    EXPECT_EQ(compiled.ok(), !wantError) << context;
    for (const auto& e : expected) {
      const bool found = std::any_of(diagnostics.begin(), diagnostics.end(), [&](const Diagnostic& d) {
        return d.severity == e.severity && d.file == e.file && d.line == e.line;
      });
      EXPECT_TRUE(found) << "no " << live::severityName(e.severity) << " at " << e.file << ":" << e.line << "\n"
                         << context;
    }
    for (const auto& d : diagnostics) {
      if (d.line == 0) continue;
      const bool expectedHere = std::any_of(expected.begin(), expected.end(), [&](const Expected& e) {
        return d.file == e.file && d.line == e.line;
      });
      EXPECT_TRUE(expectedHere) << "unexpected: " << live::formatDiagnostic(d) << "\n" << context;
    }
  }

  // common.glsl includes nested.glsl on its line 3; the root includes
  // common.glsl on its line 4. Each file's bad line is chosen by the caller.
  Files files(const std::string& rootBody, const std::string& commonBody, const std::string& nestedBody) const {
    return {
        {"shaders/main.frag", head() +           // lines 1-2
                                  "// root\n"    // 3
                                  "#include \"lib/common.glsl\"\n" +  // 4
                                  rootBody},                           // 5...
        {"shaders/lib/common.glsl", "// common\n"               // 1
                                    "float commonValue() { return 1.0; }\n"  // 2
                                    "#include \"nested.glsl\"\n" +           // 3
                                        commonBody},                         // 4...
        {"shaders/lib/nested.glsl", "// nested\n" + nestedBody},             // 2...
    };
  }
};

const std::string kGoodMain = "void main() { fragColor = vec4(commonValue() + nestedValue()); }\n";
const std::string kGoodNested = "float nestedValue() { return 2.0; }\n";
// Mesa warns about reading a local that was never written.
std::string warnLine(const std::string& name) { return "float " + name + "() { float u; return u; }\n"; }

TEST_P(DriverLogIncludes, Clean) {
  check(files(kGoodMain, "", kGoodNested), "shaders/main.frag", {});
}

TEST_P(DriverLogIncludes, ErrorInRootBeforeInclude) {
  Files f = files(kGoodMain, "", kGoodNested);
  f["shaders/main.frag"] = head() + "float before = rootUndeclared;\n#include \"lib/common.glsl\"\n" + kGoodMain;
  check(f, "shaders/main.frag", {{Severity::Error, "shaders/main.frag", 3}});
}

TEST_P(DriverLogIncludes, ErrorInIncludedFileAfterNestedInclude) {
  check(files(kGoodMain, "\nfloat bad() { return commonUndeclared; }\n", kGoodNested), "shaders/main.frag",
        {{Severity::Error, "shaders/lib/common.glsl", 5}});
}

TEST_P(DriverLogIncludes, ErrorInIncludedFileBeforeNestedInclude) {
  Files f = files(kGoodMain, "", kGoodNested);
  f["shaders/lib/common.glsl"] = "float commonValue() { return commonUndeclared; }\n#include \"nested.glsl\"\n";
  check(f, "shaders/main.frag", {{Severity::Error, "shaders/lib/common.glsl", 1}});
}

TEST_P(DriverLogIncludes, ErrorInNestedInclude) {
  check(files(kGoodMain, "", kGoodNested + "\n\nfloat bad() { return nestedUndeclared; }\n"), "shaders/main.frag",
        {{Severity::Error, "shaders/lib/nested.glsl", 5}});
}

TEST_P(DriverLogIncludes, ErrorInRootAfterInclude) {
  check(files("\n" + kGoodMain + "float bad() { return rootUndeclared; }\n", "", kGoodNested), "shaders/main.frag",
        {{Severity::Error, "shaders/main.frag", 7}});
}

TEST_P(DriverLogIncludes, WarningsInEveryFile) {
  check(files(kGoodMain + warnLine("warnRoot"), "\n" + warnLine("warnCommon"), kGoodNested + warnLine("warnNested")), "shaders/main.frag",
        {{Severity::Warning, "shaders/main.frag", 6},
         {Severity::Warning, "shaders/lib/common.glsl", 5},
         {Severity::Warning, "shaders/lib/nested.glsl", 3}});
}

TEST_P(DriverLogIncludes, ErrorsInEveryFile) {
  // Undeclared identifiers are not syntax errors: the compiler goes on and
  // reports each one.
  check(files(kGoodMain + "float r() { return rootUndeclared; }\n", "float c() { return commonUndeclared; }\n",
              kGoodNested + "float n() { return nestedUndeclared; }\n"),
        "shaders/main.frag",
        {{Severity::Error, "shaders/main.frag", 6},
         {Severity::Error, "shaders/lib/common.glsl", 4},
         {Severity::Error, "shaders/lib/nested.glsl", 3}});
}

TEST_P(DriverLogIncludes, ErrorAfterIncludeInSkippedGroup) {
  // The #line that follows the include sits in the skipped group; the one
  // expandIncludes adds after #endif puts the numbering right again.
  Files f = files(kGoodMain, "", kGoodNested);
  f["shaders/main.frag"] = head() +                                   // 1-2
                           "#ifdef NOT_DEFINED\n"                     // 3
                           "#include \"lib/nested.glsl\"\n"           // 4
                           "#endif\n"                                 // 5
                           "float nestedValue() { return 3.0; }\n"    // 6
                           "void main() { fragColor = vec4(nestedValue()) + rootUndeclared; }\n";  // 7
  check(f, "shaders/main.frag", {{Severity::Error, "shaders/main.frag", 7}});
}

TEST_P(DriverLogIncludes, ErrorInElseBranchAfterSkippedInclude) {
  Files f = files(kGoodMain, "", kGoodNested);
  f["shaders/main.frag"] = head() +                                   // 1-2
                           "#if 0\n"                                  // 3
                           "#include \"lib/nested.glsl\"\n"           // 4
                           "#else\n"                                  // 5
                           "float nestedValue() { return elseUndeclared; }\n"  // 6
                           "#endif\n"                                 // 7
                           "void main() { fragColor = vec4(nestedValue()); }\n";
  check(f, "shaders/main.frag", {{Severity::Error, "shaders/main.frag", 6}});
}

TEST_P(DriverLogIncludes, GuardedFileIncludedTwice) {
  Files f = files(kGoodMain, "", kGoodNested);
  f["shaders/lib/guarded.glsl"] = "#ifndef GUARDED\n#define GUARDED\n#include \"nested.glsl\"\nfloat g() { return 1.0; }\n"
                                  "#endif\n";
  f["shaders/main.frag"] = head() +                          // 1-2
                           "#include \"lib/guarded.glsl\"\n"  // 3
                           "#include \"lib/guarded.glsl\"\n"  // 4
                           "void main() { fragColor = vec4(g() + nestedValue()) + rootUndeclared; }\n";  // 5
  check(f, "shaders/main.frag", {{Severity::Error, "shaders/main.frag", 5}});
}

TEST_P(DriverLogIncludes, CrlfFiles) {
  Files f = files(kGoodMain, "", kGoodNested);
  f["shaders/main.frag"] = head() + "// root\r\n#include \"lib/nested.glsl\"\r\n\r\nfloat r() { return rootUndeclared; }\r\n" +
                           "void main() { fragColor = vec4(nestedValue()); }\r\n";
  f["shaders/lib/nested.glsl"] = "// nested\r\n\r\nfloat nestedValue() { return nestedUndeclared; }\r\n";
  check(f, "shaders/main.frag",
        {{Severity::Error, "shaders/main.frag", 6}, {Severity::Error, "shaders/lib/nested.glsl", 3}});
}

// An empty file expands to no strings. Compiling that fails as any empty
// shader does, and leaves no GL error behind (the soak found one: a null
// string array is GL_INVALID_VALUE, which the next frame's check reported).
TEST_F(DriverLog, NoStringsAtAllFailWithoutAGlError) {
  while (glGetError() != GL_NO_ERROR) {
  }
  const auto compiled = compileFragment({});
  EXPECT_FALSE(compiled.ok());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Why expandIncludes numbers lines across the whole expanded text instead of
// trusting the source string number: compare the file parseDriverLog takes
// from the driver's "S:" with the one the line gives. Mesa 22.3.6 reports 0
// for an undeclared identifier in string 2; the mapped place must be right
// either way.
TEST_F(DriverLog, SourceStringNumbers) {
  const Files f = {
      {"main.frag", "#version 330 core\nout vec4 fragColor;\n#include \"a.glsl\"\n"
                    "void main() { fragColor = vec4(a()); }\n"},
      {"a.glsl", "// a\nfloat a() { return aUndeclared; }\n"},
  };
  auto expanded = live::expandIncludes("main.frag", readerFor(f));
  ASSERT_TRUE(expanded.ok()) << expanded.error();
  const auto compiled = compileFragment(expanded->strings);
  ASSERT_FALSE(compiled.ok());
  const auto bySource = live::parseDriverLog(compiled.log, expanded->stringFiles);
  const auto mapped = live::parseExpandedLog(compiled.log, *expanded);
  ASSERT_EQ(bySource.size(), mapped.size());
  ASSERT_FALSE(mapped.empty()) << compiled.log;
  EXPECT_EQ(mapped.front().file, "a.glsl") << compiled.log;
  EXPECT_EQ(mapped.front().line, 2) << compiled.log;
  std::cout << "[ info ] the driver's source string number names " << (bySource.front().file.empty() ? "<none>" : bySource.front().file)
            << " for an error in a.glsl (source string 1):\n" << compiled.log;
}

INSTANTIATE_TEST_SUITE_P(DriverLogGlsl, DriverLogIncludes, ::testing::Values(110, 120, 130, 140, 150, 330, 450),
                         [](const ::testing::TestParamInfo<int>& info) { return "glsl" + std::to_string(info.param); });

}  // namespace
