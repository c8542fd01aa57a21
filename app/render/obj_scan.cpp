#include "render/obj_scan.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace ps::render {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The line's words, split at blanks; a '#' ends the line.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    out.push_back(line.substr(start, i - start));
  }
  return out;
}

enum class Number { Ok, NotFinite, BeyondFloat };

// The mesh keeps floats, so a number a double holds but a float does not
// (1e39) would come back from tinyobjloader as an infinity.
Number readNumber(std::string_view word) {
  double value = 0.0;
  const char* begin = word.data() + (!word.empty() && word.front() == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) return Number::NotFinite;
  return std::abs(value) > double(std::numeric_limits<float>::max()) ? Number::BeyondFloat : Number::Ok;
}

struct Scan {
  std::string_view text;
  const std::string& name;
  const ObjLimits& limits;
  ObjCounts counts;
  std::size_t line = 0;
  std::string problem;

  bool bad(const std::string& what) {
    problem = name + ":" + std::to_string(line) + ": " + what;
    return false;
  }

  bool numbers(const std::vector<std::string_view>& w, std::size_t least, const char* what, std::size_t& count) {
    if (w.size() < least + 1) return bad(std::string(what) + " needs " + std::to_string(least) + " numbers");
    for (std::size_t i = 1; i < w.size(); ++i) {
      const Number number = readNumber(w[i]);
      const std::string quoted = "'" + std::string(w[i].substr(0, 32)) + "'";
      if (number == Number::NotFinite) return bad(quoted + " is not a finite number");
      if (number == Number::BeyondFloat) return bad(quoted + " is beyond a float's range (3.4e38)");
    }
    if (++count > limits.maxElements)
      return bad("more than " + std::to_string(limits.maxElements) + " " + what + " elements, the most this program reads");
    return true;
  }

  // One index of a corner: 1..total, or -1..-(defined so far) counting back.
  bool index(std::string_view word, std::size_t definedSoFar, std::size_t total, const char* what) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || value == 0)
      return bad("'" + std::string(word.substr(0, 32)) + "' is not a " + what + " index (1, 2, ... or -1, -2, ...)");
    const bool ok = value > 0 ? std::size_t(value) <= total : std::size_t(-value) <= definedSoFar;
    if (!ok)
      return bad(std::string(what) + " index " + std::to_string(value) + " names none of the file's " +
                 std::to_string(value > 0 ? total : definedSoFar) + " " + what + "s" + (value > 0 ? "" : " so far"));
    return true;
  }

  bool face(const std::vector<std::string_view>& w, const ObjCounts& totals, const ObjCounts& soFar) {
    const std::size_t corners = w.size() - 1;
    if (corners < 3) return bad("a face needs at least 3 corners, this one has " + std::to_string(corners));
    if (corners > limits.maxFaceCorners)
      return bad("a face of " + std::to_string(corners) + " corners; this program reads at most " +
                 std::to_string(limits.maxFaceCorners));
    for (std::size_t i = 1; i < w.size(); ++i) {
      std::string_view parts[3];
      std::size_t n = 0;
      for (std::string_view rest = w[i];; ++n) {
        const std::size_t slash = rest.find('/');
        if (n == 3) return bad("'" + std::string(w[i].substr(0, 32)) + "' has more than three parts");
        parts[n] = rest.substr(0, slash);
        if (slash == std::string_view::npos) break;
        rest.remove_prefix(slash + 1);
      }
      if (!index(parts[0], soFar.positions, totals.positions, "position")) return false;
      if (n >= 1 && !parts[1].empty() && !index(parts[1], soFar.uvs, totals.uvs, "uv")) return false;
      if (n >= 2 && !parts[2].empty() && !index(parts[2], soFar.normals, totals.normals, "normal")) return false;
      counts.cornersWithoutUv += n < 1 || parts[1].empty();
      counts.cornersWithoutNormal += n < 2 || parts[2].empty();
    }
    ++counts.faces;
    counts.triangles += corners - 2;
    if (counts.triangles > limits.maxTriangles)
      return bad("more than " + std::to_string(limits.maxTriangles) + " triangles, the most this program reads");
    return true;
  }

  // Pass 1 counts the elements (faces may point forwards); pass 2 checks the faces.
  bool pass(bool faces, const ObjCounts& totals) {
    ObjCounts soFar;
    line = 0;
    for (std::size_t at = 0; at <= text.size();) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      ++line;
      const std::string_view lineText = text.substr(at, end - at);
      // tinyobjloader reads a line as a C string, so past a NUL it would see
      // other numbers than the ones checked here.
      if (lineText.find('\0') != std::string_view::npos) return bad("holds a NUL byte; is it a Wavefront OBJ text?");
      const auto w = words(lineText);
      at = end + 1;
      if (w.empty()) continue;
      if (!faces) {
        if (w[0] == "v" && !numbers(w, 3, "position", counts.positions)) return false;
        if (w[0] == "vt" && !numbers(w, 1, "uv", counts.uvs)) return false;
        if (w[0] == "vn" && !numbers(w, 3, "normal", counts.normals)) return false;
        continue;
      }
      soFar.positions += w[0] == "v";
      soFar.uvs += w[0] == "vt";
      soFar.normals += w[0] == "vn";
      if (w[0] == "f" && !face(w, totals, soFar)) return false;
    }
    return true;
  }
};

}  // namespace

Result<ObjCounts> scanObj(std::string_view text, const std::string& name, const ObjLimits& limits) {
  Scan scan{text, name, limits, {}, 0, {}};
  if (!scan.pass(false, {})) return fail(scan.problem);
  const ObjCounts totals = scan.counts;
  if (!scan.pass(true, totals)) return fail(scan.problem);
  if (scan.counts.faces == 0)
    return fail(name + ": no faces (f lines) to draw" +
                (totals.positions == 0 ? "; is it a Wavefront OBJ file?" : ""));
  return scan.counts;
}

}  // namespace ps::render
