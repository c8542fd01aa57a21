#include "editor/line_diff.h"

#include <algorithm>

namespace ps::editor {

namespace {

using Lines = std::vector<std::string_view>;
using Kind = DiffRun::Kind;

// One line's fate, found walking back: Equal, Removed (old line x) or Added (new line y).
struct Op {
  Kind kind;
  int x, y;
};

// The frontier after d edits: the furthest x reached on each diagonal k
// (k = x - y) from -d to d, stored at k + d.
using Frontier = std::vector<int>;

int at(const Frontier& v, int d, int k) { return v[std::size_t(k + d)]; }

// Whether the path to diagonal k after d edits came down (an added line) from k + 1.
bool cameDown(const Frontier& prev, int d, int k) {
  return k == -d || (k != d && at(prev, d - 1, k - 1) < at(prev, d - 1, k + 1));
}

// The frontiers, until one reaches the far corner; empty when maxEdits runs out.
std::vector<Frontier> search(const Lines& a, const Lines& b, int maxEdits) {
  const int n = int(a.size()), m = int(b.size());
  std::vector<Frontier> trace;
  for (int d = 0; d <= std::min(n + m, maxEdits); ++d) {
    Frontier v(std::size_t(2 * d + 1));
    for (int k = -d; k <= d; k += 2) {
      int x = d == 0 ? 0 : (cameDown(trace.back(), d, k) ? at(trace.back(), d - 1, k + 1) : at(trace.back(), d - 1, k - 1) + 1);
      int y = x - k;
      while (x < n && y < m && a[std::size_t(x)] == b[std::size_t(y)]) ++x, ++y;  // the snake
      v[std::size_t(k + d)] = x;
      if (x >= n && y >= m) {
        trace.push_back(std::move(v));
        return trace;
      }
    }
    trace.push_back(std::move(v));
  }
  return {};
}

std::vector<Op> walkBack(const std::vector<Frontier>& trace, int n, int m) {
  std::vector<Op> ops;
  int x = n, y = m;
  for (int d = int(trace.size()) - 1; d > 0; --d) {
    const int k = x - y;
    const bool down = cameDown(trace[std::size_t(d - 1)], d, k);
    const int prevK = down ? k + 1 : k - 1;
    const int prevX = at(trace[std::size_t(d - 1)], d - 1, prevK), prevY = prevX - prevK;
    const int startX = down ? prevX : prevX + 1;  // where the snake after the edit began
    for (; x > startX; --x, --y) ops.push_back({Kind::Equal, x - 1, y - 1});
    ops.push_back(down ? Op{Kind::Added, prevX, prevY} : Op{Kind::Removed, prevX, prevY});
    x = prevX;
    y = prevY;
  }
  for (; x > 0; --x, --y) ops.push_back({Kind::Equal, x - 1, y - 1});
  std::reverse(ops.begin(), ops.end());
  return ops;
}

void append(std::vector<DiffRun>& runs, Kind kind, int x, int y, int count) {
  if (count == 0) return;
  if (!runs.empty() && runs.back().kind == kind) {
    runs.back().count += count;
    return;
  }
  runs.push_back({kind, x, y, count});
}

// Removed lines first within each stretch of changes.
void appendOps(std::vector<DiffRun>& runs, const std::vector<Op>& ops, int offset) {
  for (std::size_t i = 0; i < ops.size();) {
    if (ops[i].kind == Kind::Equal) {
      append(runs, Kind::Equal, ops[i].x + offset, ops[i].y + offset, 1);
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < ops.size() && ops[j].kind != Kind::Equal) ++j;
    for (int pass = 0; pass < 2; ++pass) {
      const Kind kind = pass == 0 ? Kind::Removed : Kind::Added;
      for (std::size_t t = i; t < j; ++t) {
        if (ops[t].kind == kind) append(runs, kind, ops[t].x + offset, ops[t].y + offset, 1);
      }
    }
    i = j;
  }
}

}  // namespace

std::vector<DiffRun> diffLines(const Lines& before, const Lines& after, int maxEdits) {
  const int n = int(before.size()), m = int(after.size());
  int prefix = 0;
  while (prefix < std::min(n, m) && before[std::size_t(prefix)] == after[std::size_t(prefix)]) ++prefix;
  int suffix = 0;
  while (suffix < std::min(n, m) - prefix && before[std::size_t(n - 1 - suffix)] == after[std::size_t(m - 1 - suffix)])
    ++suffix;
  const Lines a(before.begin() + prefix, before.end() - suffix), b(after.begin() + prefix, after.end() - suffix);

  std::vector<DiffRun> runs;
  append(runs, Kind::Equal, 0, 0, prefix);
  if (const auto trace = search(a, b, maxEdits); !trace.empty() || (a.empty() && b.empty())) {
    appendOps(runs, walkBack(trace, int(a.size()), int(b.size())), prefix);
  } else {
    append(runs, Kind::Removed, prefix, prefix, int(a.size()));
    append(runs, Kind::Added, prefix + int(a.size()), prefix, int(b.size()));
  }
  append(runs, Kind::Equal, n - suffix, m - suffix, suffix);
  return runs;
}

Lines splitLines(std::string_view text) {
  Lines lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string_view::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));
  lines.push_back(text.substr(start));
  return lines;
}

}  // namespace ps::editor
