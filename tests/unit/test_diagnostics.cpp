#include "shader/diagnostics.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstddef>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace {

using ps::live::Diagnostic;
using ps::live::formatDiagnostic;
using ps::live::parseDriverLog;
using ps::live::Severity;

const std::vector<std::string> kNames{"shaders/phong.frag"};

// Parses a log that must give exactly one diagnostic.
Diagnostic parseOne(std::string_view log, const std::vector<std::string>& names = kNames) {
  const auto all = parseDriverLog(log, names);
  EXPECT_EQ(all.size(), 1u) << "log: " << log;
  return all.empty() ? Diagnostic{Severity::Note, "<none>", -1, -1, "<none>"} : all.front();
}

// ---- Mesa ----

TEST(DiagnosticMesa, ErrorWithLineAndColumn) {
  const Diagnostic d = parseOne("0:12(3): error: syntax error, unexpected IDENTIFIER, expecting ',' or ';'");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 12);
  EXPECT_EQ(d.column, 3);
  EXPECT_EQ(d.message, "syntax error, unexpected IDENTIFIER, expecting ',' or ';'");
}

TEST(DiagnosticMesa, Warning) {
  const Diagnostic d = parseOne("0:5(17): warning: `unusedThing' declared but never used");
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.column, 17);
  EXPECT_EQ(d.message, "`unusedThing' declared but never used");
}

TEST(DiagnosticMesa, MessageMayContainColons) {
  const Diagnostic d = parseOne("0:2(1): error: `foo': undeclared identifier: see line 1");
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.message, "`foo': undeclared identifier: see line 1");
}

TEST(DiagnosticMesa, SourceIndexPicksTheName) {
  const std::vector<std::string> names{"common.glsl", "shaders/phong.frag"};
  const Diagnostic d = parseOne("1:40(9): error: type mismatch", names);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 40);
  EXPECT_EQ(d.column, 9);
}

TEST(DiagnosticMesa, LeadingWhitespaceIsAllowed) {
  const Diagnostic d = parseOne("   0:8(2): error: x");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.line, 8);
  EXPECT_EQ(d.column, 2);
  EXPECT_EQ(d.message, "x");
}

// ---- NVIDIA ----

TEST(DiagnosticNvidia, ErrorWithCode) {
  const Diagnostic d = parseOne("0(12) : error C0000: syntax error, unexpected '}', expecting ',' or ';' at token \"}\"");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 12);
  EXPECT_EQ(d.column, 0);
  EXPECT_EQ(d.message, "syntax error, unexpected '}', expecting ',' or ';' at token \"}\"");
}

TEST(DiagnosticNvidia, WarningWithCode) {
  const Diagnostic d = parseOne("0(7) : warning C7555: 'varying' is deprecated, use 'in/out' instead");
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 7);
  EXPECT_EQ(d.column, 0);
  EXPECT_EQ(d.message, "'varying' is deprecated, use 'in/out' instead");
}

TEST(DiagnosticNvidia, SecondSourceString) {
  const Diagnostic d = parseOne("1(3) : error C1008: undefined variable \"n\"", {"a.vert", "b.vert"});
  EXPECT_EQ(d.file, "b.vert");
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.message, "undefined variable \"n\"");
}

// ---- ERROR: / WARNING: (AMD, Intel, Apple, glslang) ----

TEST(DiagnosticSeverityFirst, ErrorForm) {
  const Diagnostic d = parseOne("ERROR: 0:12: 'foo' : undeclared identifier");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 12);
  EXPECT_EQ(d.column, 0);
  EXPECT_EQ(d.message, "'foo' : undeclared identifier");
}

TEST(DiagnosticSeverityFirst, WarningForm) {
  const Diagnostic d = parseOne("WARNING: 0:3: 'precision' : unsupported qualifier");
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.file, "shaders/phong.frag");
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.message, "'precision' : unsupported qualifier");
}

TEST(DiagnosticSeverityFirst, LowerCaseErrorWithoutALocation) {
  const Diagnostic d = parseOne("error: linking failed");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.file, "");
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.column, 0);
  EXPECT_EQ(d.message, "linking failed");
}

TEST(DiagnosticSeverityFirst, SummaryLineWithoutALocationKeepsItsText) {
  // glslang ends with a count; it is an error but names no place.
  const Diagnostic d = parseOne("ERROR: 2 compilation errors.  No code generated.");
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.file, "");
  EXPECT_EQ(d.message, "2 compilation errors.  No code generated.");
}

// ---- source names ----

TEST(DiagnosticSourceNames, IndexBeyondTheNamesGivesNoFileButKeepsTheLine) {
  const Diagnostic mesa = parseOne("3:12(4): error: x", {"only.frag"});
  EXPECT_EQ(mesa.file, "");
  EXPECT_EQ(mesa.line, 12);
  EXPECT_EQ(mesa.column, 4);
  EXPECT_EQ(mesa.severity, Severity::Error);

  const Diagnostic nvidia = parseOne("1(5) : error C0000: y", {"only.frag"});
  EXPECT_EQ(nvidia.file, "");
  EXPECT_EQ(nvidia.line, 5);

  const Diagnostic severityFirst = parseOne("ERROR: 9:2: z", {"only.frag"});
  EXPECT_EQ(severityFirst.file, "");
  EXPECT_EQ(severityFirst.line, 2);
}

TEST(DiagnosticSourceNames, NoNamesAtAllGivesNoFile) {
  const Diagnostic d = parseOne("0:1(1): error: x", {});
  EXPECT_EQ(d.file, "");
  EXPECT_EQ(d.line, 1);
}

// ---- what the parser does not recognise ----

TEST(DiagnosticUnrecognised, GarbageIsKeptAsANote) {
  const Diagnostic d = parseOne("garbage here");
  EXPECT_EQ(d.severity, Severity::Note);
  EXPECT_EQ(d.file, "");
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.column, 0);
  EXPECT_EQ(d.message, "garbage here");
}

TEST(DiagnosticUnrecognised, RawTextIsTrimmed) {
  const Diagnostic d = parseOne("\t  Vertex info  \t");
  EXPECT_EQ(d.severity, Severity::Note);
  EXPECT_EQ(d.message, "Vertex info");
}

TEST(DiagnosticUnrecognised, LocationWithoutASeverityIsANote) {
  const Diagnostic d = parseOne("0:12(3): something else");
  EXPECT_EQ(d.severity, Severity::Note);
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.message, "0:12(3): something else");
}

TEST(DiagnosticUnrecognised, OverflowingNumbersAreKeptAsNotes) {
  for (const char* line : {"0:99999999999(3): error: big line", "99999999999:1(1): error: big source",
                           "0:1(99999999999): error: big column", "0(99999999999) : error C0000: big"}) {
    const Diagnostic d = parseOne(line);
    EXPECT_EQ(d.severity, Severity::Note) << line;
    EXPECT_EQ(d.line, 0) << line;
    EXPECT_EQ(d.column, 0) << line;
    EXPECT_EQ(d.message, line);
  }
}

// ---- whole logs ----

TEST(DiagnosticLog, EmptyLogGivesNothing) {
  EXPECT_TRUE(parseDriverLog("", kNames).empty());
  EXPECT_TRUE(parseDriverLog("\n\n  \n\t\r\n", kNames).empty());
}

TEST(DiagnosticLog, EveryLineInOrder) {
  const std::string log =
      "0:1(2): warning: first\n"
      "\n"
      "Fragment info\n"
      "0:3(4): error: second\n"
      "error: linking failed\n";
  const auto all = parseDriverLog(log, kNames);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].severity, Severity::Warning);
  EXPECT_EQ(all[0].message, "first");
  EXPECT_EQ(all[1].severity, Severity::Note);
  EXPECT_EQ(all[1].message, "Fragment info");
  EXPECT_EQ(all[2].severity, Severity::Error);
  EXPECT_EQ(all[2].line, 3);
  EXPECT_EQ(all[2].message, "second");
  EXPECT_EQ(all[3].message, "linking failed");
  EXPECT_EQ(all[3].line, 0);
}

TEST(DiagnosticLog, LastLineWithoutANewline) {
  const auto all = parseDriverLog("0:1(1): error: a\n0:2(1): error: b", kNames);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].line, 2);
  EXPECT_EQ(all[1].message, "b");
}

TEST(DiagnosticLog, CrLfLineEndings) {
  const auto all = parseDriverLog("0:1(2): error: first\r\n0(3) : warning C7555: second\r\nERROR: 0:5: third\r\n"
                                  "odd line\r\n",
                                  kNames);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].message, "first");
  EXPECT_EQ(all[0].line, 1);
  EXPECT_EQ(all[0].column, 2);
  EXPECT_EQ(all[1].message, "second");
  EXPECT_EQ(all[1].severity, Severity::Warning);
  EXPECT_EQ(all[1].line, 3);
  EXPECT_EQ(all[2].message, "third");
  EXPECT_EQ(all[2].line, 5);
  EXPECT_EQ(all[3].message, "odd line");
  for (const auto& d : all) EXPECT_EQ(d.message.find('\r'), std::string::npos) << d.message;
}

// ---- robustness: random logs never crash and never lose a line ----

std::size_t countNonBlankLines(std::string_view log) {
  std::size_t count = 0;
  while (!log.empty()) {
    const std::size_t end = log.find('\n');
    const std::string_view line = log.substr(0, end);
    log.remove_prefix(end == std::string_view::npos ? log.size() : end + 1);
    for (char c : line) {
      if (!std::isspace(static_cast<unsigned char>(c))) {
        ++count;
        break;
      }
    }
  }
  return count;
}

void checkInvariants(const std::string& log, const std::vector<std::string>& names) {
  const auto all = parseDriverLog(log, names);
  ASSERT_EQ(all.size(), countNonBlankLines(log)) << "a line was dropped or split";
  for (const auto& d : all) {
    ASSERT_TRUE(d.severity == Severity::Error || d.severity == Severity::Warning || d.severity == Severity::Note);
    ASSERT_NE(log.find(d.message), std::string::npos) << "the message is not text from the log";
    if (!d.file.empty()) {
      bool known = false;
      for (const auto& n : names) known = known || n == d.file;
      ASSERT_TRUE(known) << "unknown file " << d.file;
    }
    const std::string formatted = formatDiagnostic(d);
    ASSERT_NE(formatted.find(d.message), std::string::npos);
  }
}

TEST(DiagnosticRobustness, RandomBytes) {
  std::mt19937 rng(148);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 4000);
  for (int round = 0; round < 300; ++round) {
    std::string log(std::size_t(length(rng)), '\0');
    for (char& c : log) c = char(byte(rng));
    checkInvariants(log, kNames);
    if (HasFatalFailure()) return;
  }
}

TEST(DiagnosticRobustness, RandomTokens) {
  // Pieces of real log syntax, shuffled, hit far more of the parser than bytes do.
  const std::vector<std::string> tokens{"0",     "1",        "12",      "3",    ":",       "(",       ")",
                                        " ",     "\t",       "\r",      "\n",   "error",   "ERROR",   "warning",
                                        "WARNING", "info",   "INFO",    "C0000", " : ",    "-",       "-7",
                                        "99999999999", "2147483647", "2147483648", "'foo'", "syntax", "\r\n", ""};
  const std::vector<std::string> names{"a.vert", "b.frag"};
  std::mt19937 rng(20240601);
  std::uniform_int_distribution<std::size_t> pick(0, tokens.size() - 1);
  std::uniform_int_distribution<int> count(0, 200);
  for (int round = 0; round < 3000; ++round) {
    std::string log;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) log += tokens[pick(rng)];
    checkInvariants(log, names);
    if (HasFatalFailure()) return;
  }
}

TEST(DiagnosticRobustness, VeryLongLines) {
  std::string log = "0:12(3): error: " + std::string(1 << 20, 'x') + "\n";
  log += std::string(1 << 20, '9') + ":1(1): error: huge source index\n";
  log += "0:" + std::string(100000, '1') + "(2): error: huge line\n";
  log += std::string(1 << 20, ':') + "\n";
  log += std::string(1 << 20, '(') + "\n";
  checkInvariants(log, kNames);
  const auto all = parseDriverLog(log, kNames);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[0].line, 12);
  EXPECT_EQ(all[0].message.size(), std::size_t(1) << 20);
}

TEST(DiagnosticRobustness, IntLimits) {
  const Diagnostic max = parseOne("0:2147483647(2147483647): error: at the limit");
  EXPECT_EQ(max.line, 2147483647);
  EXPECT_EQ(max.column, 2147483647);
  const Diagnostic over = parseOne("0:2147483648(1): error: one past the limit");
  EXPECT_EQ(over.severity, Severity::Note);
  EXPECT_EQ(over.line, 0);
}

// KNOWN BUG, disabled until diagnostics.cpp is fixed (run with
// --gtest_also_run_disabled_tests): Cursor::number() uses std::from_chars,
// which accepts a minus sign, so "0:-5(3): error: neg" gives line -5 although
// the header promises a 1-based line or 0; formatDiagnostic then skips the
// line but prints the column in its place: "shaders/phong.frag:3: error: neg",
// pointing at line 3.
TEST(DiagnosticRobustness, NegativeLineIsNotReportedAsALocation) {
  const Diagnostic d = parseOne("0:-5(3): error: neg");
  EXPECT_GE(d.line, 0);
  EXPECT_GE(d.column, 0);
  EXPECT_EQ(formatDiagnostic(d).find("phong.frag:3:"), std::string::npos) << formatDiagnostic(d);
}

// ---- formatting ----

TEST(DiagnosticFormat, FileLineColumn) {
  EXPECT_EQ(formatDiagnostic({Severity::Error, "shaders/phong.frag", 12, 3, "syntax error"}),
            "shaders/phong.frag:12:3: error: syntax error");
}

TEST(DiagnosticFormat, OmitsAMissingColumn) {
  EXPECT_EQ(formatDiagnostic({Severity::Warning, "a.vert", 7, 0, "deprecated"}), "a.vert:7: warning: deprecated");
}

TEST(DiagnosticFormat, OmitsAMissingLine) {
  EXPECT_EQ(formatDiagnostic({Severity::Error, "a.vert + b.frag", 0, 0, "link failed"}),
            "a.vert + b.frag: error: link failed");
}

TEST(DiagnosticFormat, OmitsAMissingFile) {
  EXPECT_EQ(formatDiagnostic({Severity::Note, "", 0, 0, "Vertex info"}), "note: Vertex info");
  EXPECT_EQ(formatDiagnostic({Severity::Error, "", 0, 0, "linking failed"}), "error: linking failed");
}

TEST(DiagnosticFormat, SeverityNames) {
  EXPECT_STREQ(ps::live::severityName(Severity::Error), "error");
  EXPECT_STREQ(ps::live::severityName(Severity::Warning), "warning");
  EXPECT_STREQ(ps::live::severityName(Severity::Note), "note");
}

TEST(DiagnosticFormat, RoundTripFromAMesaLine) {
  const auto all = parseDriverLog("0:12(3): error: syntax error, unexpected '}'", kNames);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(formatDiagnostic(all[0]), "shaders/phong.frag:12:3: error: syntax error, unexpected '}'");
}

}  // namespace

// Mesa lists overload candidates as indented lines at the same place; they
// belong to the error above them, so the count of errors is the real one.
TEST(DiagnosticsMesa, IndentedCandidateLinesJoinTheirError) {
  const std::string log =
      "0:39(11): error: no matching function for call to `reflect(vec3, error)'; candidates are:\n"
      "0:39(11): error:    float reflect(float, float)\n"
      "0:39(11): error:    vec3 reflect(vec3, vec3)\n"
      "0:43(30): warning: `R' used uninitialized\n";
  const auto d = ps::live::parseDriverLog(log, {"p.frag"});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].line, 39);
  EXPECT_NE(d[0].message.find("candidates are:"), std::string::npos);
  EXPECT_NE(d[0].message.find("vec3 reflect(vec3, vec3)"), std::string::npos);
  EXPECT_EQ(d[1].severity, ps::live::Severity::Warning);
  EXPECT_EQ(d[1].line, 43);
}

TEST(DiagnosticsMesa, UnindentedErrorsAtOnePlaceStaySeparate) {
  const auto d = ps::live::parseDriverLog("0:5(1): error: first\n0:5(1): error: second\n", {"a.frag"});
  EXPECT_EQ(d.size(), 2u);
}

// Mesa 22.3's link log for a varying the vertex shader does not write, as
// it is (tests/corpus/shaders/unmatched_varying.frag): one warning three
// times, each period at the start of the next line.
TEST(DiagnosticsMesa, ARepeatedLinkWarningIsOneWarningWithoutItsStrayPeriods) {
  const auto d = ps::live::parseLinkLog(
      "warning: fragment shader varying v not written by vertex shader\n"
      ".warning: fragment shader varying v not written by vertex shader\n"
      ".warning: fragment shader varying v not written by vertex shader\n"
      ".\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].severity, Severity::Warning);
  EXPECT_EQ(d[0].message, "fragment shader varying v not written by vertex shader");
}
