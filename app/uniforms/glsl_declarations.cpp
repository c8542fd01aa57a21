#include "uniforms/glsl_declarations.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <set>

namespace ps::live::glsl {

namespace {

const std::set<std::string_view>& qualifiers() {
  static const std::set<std::string_view> q = {
      "uniform",   "highp",  "mediump",  "lowp",     "invariant", "precise",  "const",
      "flat",      "smooth", "noperspective", "centroid", "coherent", "volatile", "restrict",
      "readonly",  "writeonly"};
  return q;
}


// `[N]` at tokens[k]: advances past it and returns N, 0 when it is not a
// plain positive number; -1 (and k unchanged) when there is no '['.
int parseArraySuffix(const std::vector<Token>& s, std::size_t& k) {
  if (k >= s.size() || s[k].text != "[") return -1;
  std::size_t end = k + 1;
  int depth = 1;
  for (; end < s.size(); ++end) {
    if (s[end].text == "[") ++depth;
    if (s[end].text == "]" && --depth == 0) break;
  }
  int size = 0;
  if (end == k + 2) {
    const auto t = s[k + 1].text;
    int n = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (ec == std::errc() && p == t.data() + t.size() && n > 0) size = n;
    // 4u and the like
    if (ec == std::errc() && p + 1 == t.data() + t.size() && (*p == 'u' || *p == 'U') && n > 0) size = n;
  }
  k = std::min(end + 1, s.size());
  return size;
}

// The uniforms one statement declares (none unless it is a `uniform`
// declaration; an interface block `uniform B { ... }` declares none here).
void parseStatement(const std::vector<Token>& s, bool endsWithBrace, std::vector<Declaration>& out) {
  std::size_t k = 0;
  bool isUniform = false;
  while (k < s.size()) {
    const auto t = s[k].text;
    if (t == "layout" && k + 1 < s.size() && s[k + 1].text == "(") {
      int depth = 0;
      for (++k; k < s.size(); ++k) {
        if (s[k].text == "(") ++depth;
        if (s[k].text == ")" && --depth == 0) break;
      }
      ++k;
      continue;
    }
    if (!qualifiers().count(t)) break;
    isUniform = isUniform || t == "uniform";
    ++k;
  }
  if (!isUniform || endsWithBrace || k >= s.size() || !isIdentStart(s[k].text.front())) return;
  const std::string type(s[k].text);
  ++k;
  const int typeArray = parseArraySuffix(s, k);
  while (k < s.size() && isIdentStart(s[k].text.front())) {
    Declaration d{std::string(s[k].text), type, typeArray >= 0 ? typeArray : 1, s[k].line};
    ++k;
    const int nameArray = parseArraySuffix(s, k);
    if (nameArray >= 0) d.arraySize = nameArray;
    if (k < s.size() && s[k].text == "=") {
      int depth = 0;
      for (; k < s.size(); ++k) {
        const auto t = s[k].text;
        if (t == "(" || t == "[") ++depth;
        if (t == ")" || t == "]") --depth;
        if (t == "," && depth == 0) break;
      }
    }
    out.push_back(std::move(d));
    if (k < s.size() && s[k].text == ",") {
      ++k;
    } else {
      break;
    }
  }
}

}  // namespace

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<CleanLine> stripComments(const std::vector<LineRef>& lines) {
  std::vector<CleanLine> out;
  out.reserve(lines.size());
  bool inBlock = false;
  for (const auto& ref : lines) {
    std::string_view text = ref.text;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    CleanLine clean;
    const bool startedInBlock = inBlock;
    std::size_t i = 0;
    while (i < text.size()) {
      if (inBlock) {
        const auto end = text.find("*/", i);
        if (end == std::string_view::npos) {
          i = text.size();
        } else {
          inBlock = false;
          clean.code += ' ';
          i = end + 2;
        }
      } else if (text.compare(i, 2, "//") == 0) {
        clean.comment = std::string(text.substr(i + 2));
        clean.commentColumn = int(i) + 3;
        i = text.size();
      } else if (text.compare(i, 2, "/*") == 0) {
        inBlock = true;
        clean.code += ' ';
        i += 2;
      } else {
        clean.code += text[i++];
      }
    }
    if (!startedInBlock) {
      const auto first = clean.code.find_first_not_of(" \t");
      if (first != std::string::npos && clean.code[first] == '#') clean.code.clear();
    }
    out.push_back(std::move(clean));
  }
  return out;
}

std::vector<Token> tokenize(const std::vector<CleanLine>& lines) {
  std::vector<Token> tokens;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const std::string& s = lines[l].code;
    std::size_t i = 0;
    while (i < s.size()) {
      const char c = s[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (isIdentStart(c)) {
        std::size_t j = i + 1;
        while (j < s.size() && isIdentChar(s[j])) ++j;
        tokens.push_back({std::string_view(s).substr(i, j - i), l});
        i = j;
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
        std::size_t j = i + 1;
        while (j < s.size() && (isIdentChar(s[j]) || s[j] == '.' ||
                                ((s[j] == '+' || s[j] == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E')))) {
          ++j;
        }
        tokens.push_back({std::string_view(s).substr(i, j - i), l});
        i = j;
      } else {
        tokens.push_back({std::string_view(s).substr(i, 1), l});
        ++i;
      }
    }
  }
  return tokens;
}

std::vector<Declaration> findDeclarations(const std::vector<Token>& tokens) {
  std::vector<Declaration> out;
  std::vector<Token> statement;
  for (const auto& t : tokens) {
    if (t.text == ";" || t.text == "{" || t.text == "}") {
      parseStatement(statement, t.text == "{", out);
      statement.clear();
    } else {
      statement.push_back(t);
    }
  }
  parseStatement(statement, false, out);
  return out;
}

std::vector<LineRef> splitLines(const std::string& file, std::string_view text) {
  std::vector<LineRef> out;
  int number = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto nl = text.find('\n', start);
    const auto end = nl == std::string_view::npos ? text.size() : nl;
    out.push_back({file, number++, text.substr(start, end - start)});
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return out;
}

}  // namespace ps::live::glsl
