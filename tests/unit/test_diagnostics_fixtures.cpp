// Whole compile logs in the forms drivers print them, run through
// parseDriverLog and, for shaders split by live::expandIncludes, through
// parseExpandedLog. The NVIDIA and "ERROR:" logs are written the way those
// drivers word them (they honour `#line L S`, so they print the expanded
// line and the string index); the Mesa one was captured from llvmpipe
// (Mesa 22.3.6), which prints the right line but source string 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "shader/diagnostics.h"
#include "shader/shader_source.h"

namespace {

using ps::Result;
using ps::live::Diagnostic;
using ps::live::ExpandedSource;
using ps::live::parseDriverLog;
using ps::live::parseExpandedLog;
using ps::live::Severity;

using Files = std::map<std::string, std::string>;

ExpandedSource expandOrFail(const Files& files, const std::string& root) {
  auto reader = [&files](const std::filesystem::path& p) -> Result<std::string> {
    auto it = files.find(p.generic_string());
    if (it == files.end()) return ps::fail("no such file: " + p.generic_string());
    return it->second;
  };
  auto e = ps::live::expandIncludes(root, reader);
  EXPECT_TRUE(e.ok()) << e.error();
  return e.ok() ? std::move(*e) : ExpandedSource{};
}

// The line of the expanded text that holds line `line` of `file` (the first
// copy, if the file is included more than once): what a driver that obeys
// #line prints for it.
int expandedLine(const ExpandedSource& e, const std::string& file, int line) {
  for (std::size_t i = 0; i < e.lines.size(); ++i) {
    if (e.lines[i].line == line && e.stringFiles[e.lines[i].string] == file) return int(i) + 1;
  }
  ADD_FAILURE() << file << ":" << line << " is not in the expansion";
  return 0;
}

// The source string holding that line.
int stringOf(const ExpandedSource& e, const std::string& file, int line) {
  const int g = expandedLine(e, file, line);
  return g > 0 ? int(e.lines[std::size_t(g - 1)].string) : -1;
}

std::string where(const Diagnostic& d) { return d.file + ":" + std::to_string(d.line); }

// shaders/phong.frag includes lib/common.glsl (line 4), which includes
// lights.glsl (line 2); the root goes on after its include.
const Files kTree = {
    {"shaders/phong.frag",
     "#version 330 core\n"                   // 1
     "in vec3 vNormal;\n"                    // 2
     "out vec4 fragColor;\n"                 // 3
     "#include \"lib/common.glsl\"\n"        // 4
     "void main() {\n"                       // 5
     "  fragColor = vec4(shade(vNormal));\n"  // 6
     "}\n"},                                 // 7
    {"shaders/lib/common.glsl",
     "// common\n"                           // 1
     "#include \"lights.glsl\"\n"            // 2
     "vec3 shade(vec3 n) {\n"                // 3
     "  return max(dot(n, lightDir), 0.0) * albedo;\n"  // 4
     "}\n"},                                 // 5
    {"shaders/lib/lights.glsl",
     "uniform vec3 lightDir;\n"              // 1
     "uniform vec3 lightColour;\n"},         // 2
};

// ---- NVIDIA ----

TEST(DiagnosticFixtureNvidia, SingleFileLog) {
  const std::string log =
      "0(3) : warning C7022: unrecognized profile specifier \"foo\"\n"
      "0(12) : error C0000: syntax error, unexpected '}' at token \"}\"\n"
      "0(12) : error C0501: type name expected at token \"}\"\n";
  const auto all = parseDriverLog(log, {"shaders/phong.frag"});
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].severity, Severity::Warning);
  EXPECT_EQ(where(all[0]), "shaders/phong.frag:3");
  EXPECT_EQ(all[0].column, 0);
  EXPECT_EQ(all[0].message, "unrecognized profile specifier \"foo\"");
  EXPECT_EQ(all[1].severity, Severity::Error);
  EXPECT_EQ(where(all[1]), "shaders/phong.frag:12");
  EXPECT_EQ(all[1].message, "syntax error, unexpected '}' at token \"}\"");
  EXPECT_EQ(all[2].severity, Severity::Error);
  EXPECT_EQ(where(all[2]), "shaders/phong.frag:12");
  EXPECT_EQ(all[2].message, "type name expected at token \"}\"");
}

TEST(DiagnosticFixtureNvidia, MultiStringLog) {
  const std::vector<std::string> names = {"prelude.glsl", "shaders/phong.frag", "lights.glsl"};
  const std::string log =
      "1(7) : error C1008: undefined variable \"albedo\"\r\n"
      "2(4) : warning C7050: \"u\" might be used before being initialized\r\n"
      "0(2) : error C0000: syntax error, unexpected identifier, expecting \"::\" at token \"x\"\r\n";
  const auto all = parseDriverLog(log, names);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(where(all[0]), "shaders/phong.frag:7");
  EXPECT_EQ(all[0].message, "undefined variable \"albedo\"");
  EXPECT_EQ(all[1].severity, Severity::Warning);
  EXPECT_EQ(where(all[1]), "lights.glsl:4");
  EXPECT_EQ(where(all[2]), "prelude.glsl:2");
}

TEST(DiagnosticFixtureNvidia, LocationlessLinesAreKept) {
  // NVIDIA words some messages with no source string: "(0) : error ...".
  const auto all = parseDriverLog("(0) : error C5145: must write to gl_Position\n", {"a.vert"});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].line, 0);
  EXPECT_NE(all[0].message.find("C5145: must write to gl_Position"), std::string::npos);
}

TEST(DiagnosticFixtureNvidia, IncludedFilesGetTheirOwnLines) {
  const ExpandedSource e = expandOrFail(kTree, "shaders/phong.frag");
  // What NVIDIA prints for errors at common.glsl:4 (albedo), lights.glsl:2
  // and phong.frag:6: the string index and the expanded line.
  auto at = [&](const std::string& file, int line) {
    return std::to_string(stringOf(e, file, line)) + "(" + std::to_string(expandedLine(e, file, line)) + ")";
  };
  const std::string log = at("shaders/lib/common.glsl", 4) + " : error C1008: undefined variable \"albedo\"\n" +
                          at("shaders/lib/lights.glsl", 2) + " : warning C7533: global variable lightColour is unused\n" +
                          at("shaders/phong.frag", 6) + " : error C1102: incompatible type for parameter #1 (\"n\")\n";
  const auto all = parseExpandedLog(log, e);
  ASSERT_EQ(all.size(), 3u) << log;
  EXPECT_EQ(where(all[0]), "shaders/lib/common.glsl:4") << log;
  EXPECT_EQ(all[0].message, "undefined variable \"albedo\"");
  EXPECT_EQ(where(all[1]), "shaders/lib/lights.glsl:2") << log;
  EXPECT_EQ(all[1].severity, Severity::Warning);
  EXPECT_EQ(where(all[2]), "shaders/phong.frag:6") << log;
  // For a driver that prints the right string index, the file from
  // parseDriverLog alone agrees; only the line needs mapping.
  const auto bySource = parseDriverLog(log, e.stringFiles);
  EXPECT_EQ(bySource[0].file, "shaders/lib/common.glsl");
  EXPECT_EQ(bySource[2].file, "shaders/phong.frag");
}

// ---- ERROR: form (AMD, Intel on Windows, Apple, glslang) ----

TEST(DiagnosticFixtureErrorForm, MultiStringLogWithSummary) {
  const std::vector<std::string> names = {"common.glsl", "shaders/phong.frag", "lights.glsl"};
  const std::string log =
      "ERROR: 0:12: 'foo' : undeclared identifier\n"
      "ERROR: 1:4: 'assign' :  cannot convert from 'float' to 'vec3'\n"
      "WARNING: 2:7: 'x' : variable may be used before it is initialized\n"
      "ERROR: 2 compilation errors.  No code generated.\n"
      "\n";
  const auto all = parseDriverLog(log, names);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].severity, Severity::Error);
  EXPECT_EQ(where(all[0]), "common.glsl:12");
  EXPECT_EQ(all[0].message, "'foo' : undeclared identifier");
  EXPECT_EQ(where(all[1]), "shaders/phong.frag:4");
  EXPECT_EQ(all[1].message, "'assign' :  cannot convert from 'float' to 'vec3'");
  EXPECT_EQ(all[2].severity, Severity::Warning);
  EXPECT_EQ(where(all[2]), "lights.glsl:7");
  // The summary has no place; it is kept, word for word.
  EXPECT_EQ(all[3].severity, Severity::Error);
  EXPECT_EQ(all[3].file, "");
  EXPECT_EQ(all[3].line, 0);
  EXPECT_EQ(all[3].message, "2 compilation errors.  No code generated.");
}

TEST(DiagnosticFixtureErrorForm, AppleWording) {
  const auto all = parseDriverLog("ERROR: 0:9: Use of undeclared identifier 'albedo'\n", {"shaders/phong.frag"});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(where(all[0]), "shaders/phong.frag:9");
  EXPECT_EQ(all[0].message, "Use of undeclared identifier 'albedo'");
}

TEST(DiagnosticFixtureErrorForm, IncludedFilesGetTheirOwnLines) {
  const ExpandedSource e = expandOrFail(kTree, "shaders/phong.frag");
  auto at = [&](const std::string& file, int line) {
    return std::to_string(stringOf(e, file, line)) + ":" + std::to_string(expandedLine(e, file, line));
  };
  const std::string log = "ERROR: " + at("shaders/lib/common.glsl", 4) + ": 'albedo' : undeclared identifier\n" +
                          "WARNING: " + at("shaders/lib/lights.glsl", 1) + ": 'lightDir' : unused\n" + "ERROR: " +
                          at("shaders/phong.frag", 7) + ": '' : syntax error\n" +
                          "ERROR: 2 compilation errors.  No code generated.\n";
  const auto all = parseExpandedLog(log, e);
  ASSERT_EQ(all.size(), 4u) << log;
  EXPECT_EQ(where(all[0]), "shaders/lib/common.glsl:4") << log;
  EXPECT_EQ(where(all[1]), "shaders/lib/lights.glsl:1") << log;
  EXPECT_EQ(all[1].severity, Severity::Warning);
  EXPECT_EQ(where(all[2]), "shaders/phong.frag:7") << log;
  EXPECT_EQ(all[3].line, 0);
  EXPECT_EQ(all[3].file, "");
}

// ---- Mesa, captured ----

TEST(DiagnosticFixtureMesa, WrongSourceNumberIsMappedByLine) {
  // From tests/gl/test_driver_logs.cpp (DriverLog.SourceStringNumbers) on
  // llvmpipe: the error in a.glsl (string 1) says string 0 for one message
  // and string 1 for the next, both on expanded line 6 = a.glsl:2.
  const Files files = {
      {"main.frag", "#version 330 core\nout vec4 fragColor;\n#include \"a.glsl\"\n"
                    "void main() { fragColor = vec4(a()); }\n"},
      {"a.glsl", "// a\nfloat a() { return aUndeclared; }\n"},
  };
  const ExpandedSource e = expandOrFail(files, "main.frag");
  const std::string log =
      "0:6(20): error: `aUndeclared' undeclared\n"
      "1:6(13): error: `return' with wrong type error, in function `a' returning float\n";
  const auto bySource = parseDriverLog(log, e.stringFiles);
  ASSERT_EQ(bySource.size(), 2u);
  EXPECT_EQ(where(bySource[0]), "main.frag:6");  // what trusting the source number would say
  const auto all = parseExpandedLog(log, e);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(where(all[0]), "a.glsl:2");
  EXPECT_EQ(all[0].column, 20);
  EXPECT_EQ(all[0].message, "`aUndeclared' undeclared");
  EXPECT_EQ(where(all[1]), "a.glsl:2");
  EXPECT_EQ(all[1].column, 13);
}

TEST(DiagnosticFixtureMesa, EndOfInputErrorGoesToTheLastLine) {
  const ExpandedSource e = expandOrFail(kTree, "shaders/phong.frag");
  const int past = int(e.lines.size()) + 1;
  const auto all =
      parseExpandedLog("0:" + std::to_string(past) + "(1): error: syntax error, unexpected end of file\n", e);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(where(all[0]), "shaders/phong.frag:7");
}

// ---- malformed logs ----

TEST(DiagnosticFixtureMalformed, OddLinesDoNotCrashAndAreKept) {
  const ExpandedSource e = expandOrFail(kTree, "shaders/phong.frag");
  const std::vector<std::string> lines = {
      "0(",
      "0(12",
      "0(12) :",
      "0(12) : error",
      "ERROR:",
      "ERROR: 0:",
      "ERROR: 0:12",
      "ERROR: :12: x",
      "0:12(: error: x",
      "0:99999999999999(1): error: overflowing line",
      "99999999999999(2) : error C0000: overflowing source",
      "-5:3(1): error: negative source",
      "0:-3(1): error: negative line",
      "0:0(0): error: line zero",
      "7:2(1): error: source beyond the strings",
      std::string("0:2(1): error: a NUL \0 inside", 29),
      "\t\t   ",
      "\r",
      ":::::",
      "(((((",
      "error: link failed",
  };
  std::string log;
  for (const auto& l : lines) log += l + "\n";
  std::vector<Diagnostic> all;
  ASSERT_NO_FATAL_FAILURE(all = parseExpandedLog(log, e));
  for (const auto& d : all) {
    if (d.line > 0) {
      // Whatever was parsed as located is a real line of a real file.
      EXPECT_TRUE(d.file == "shaders/phong.frag" || d.file == "shaders/lib/common.glsl" ||
                  d.file == "shaders/lib/lights.glsl")
          << where(d);
    }
  }
  // Every non-blank line is kept in some form.
  std::size_t nonBlank = 0;
  for (const auto& l : lines) nonBlank += l.find_first_not_of(" \t\r") != std::string::npos;
  EXPECT_EQ(all.size(), nonBlank);
}

TEST(DiagnosticFixtureMalformed, RandomLogsMapOnlyToRealLines) {
  const ExpandedSource e = expandOrFail(kTree, "shaders/phong.frag");
  std::map<std::string, int> lengths;
  for (const auto& [file, text] : kTree) lengths[file] = int(std::count(text.begin(), text.end(), '\n'));
  const std::vector<std::string> tokens = {"0",  "1",     "2",     "4",     "17",      "-1",     "99999999999", ":",
                                           "(",  ")",     " : ",   "error", "warning", "ERROR:", "WARNING:",    "C0000",
                                           "x",  "\n",    "\r\n",  " ",     "'",       "\"",     "\t",          "info"};
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, tokens.size() - 1);
  std::uniform_int_distribution<int> length(0, 40);
  for (int round = 0; round < 2000; ++round) {
    std::string log;
    for (int i = length(rng); i > 0; --i) log += tokens[pick(rng)];
    const auto all = parseExpandedLog(log, e);
    for (const auto& d : all) {
      if (d.line <= 0) continue;
      auto it = lengths.find(d.file);
      ASSERT_NE(it, lengths.end()) << "log: " << log << "\ngave " << where(d);
      EXPECT_LE(d.line, it->second) << "log: " << log;
    }
  }
}

}  // namespace
