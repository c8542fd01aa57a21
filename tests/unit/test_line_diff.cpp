// Our line diff (Myers' O(ND)): runs of equal, removed and added lines that
// turn the old text into the new one, with as few changed lines as a
// longest-common-subsequence count says is possible.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "editor/line_diff.h"

namespace {

using ps::editor::DiffRun;
using ps::editor::diffLines;
using ps::editor::splitLines;
using Kind = DiffRun::Kind;
using Lines = std::vector<std::string_view>;

// The new text rebuilt from the old one and the runs, checking every run's places.
Lines apply(const Lines& a, const Lines& b, const std::vector<DiffRun>& runs) {
  Lines out;
  int x = 0, y = 0;
  for (const DiffRun& r : runs) {
    EXPECT_GT(r.count, 0);
    if (r.kind != Kind::Added) {
      EXPECT_EQ(r.oldStart, x);
    }
    if (r.kind != Kind::Removed) {
      EXPECT_EQ(r.newStart, y);
    }
    for (int i = 0; i < r.count; ++i) {
      if (r.kind == Kind::Equal) {
        EXPECT_EQ(a[std::size_t(x + i)], b[std::size_t(y + i)]);
      }
      if (r.kind != Kind::Removed) out.push_back(b[std::size_t(y + i)]);
    }
    if (r.kind != Kind::Added) x += r.count;
    if (r.kind != Kind::Removed) y += r.count;
  }
  EXPECT_EQ(x, int(a.size()));
  return out;
}

int changed(const std::vector<DiffRun>& runs) {
  int n = 0;
  for (const DiffRun& r : runs) n += r.kind == Kind::Equal ? 0 : r.count;
  return n;
}

int lcs(const Lines& a, const Lines& b) {
  std::vector<std::vector<int>> t(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j)
      t[i][j] = a[i - 1] == b[j - 1] ? t[i - 1][j - 1] + 1 : std::max(t[i - 1][j], t[i][j - 1]);
  return t[a.size()][b.size()];
}

TEST(LineDiff, RunsOfAChangedText) {
  const auto a = splitLines("a\nb\nc\nd"), b = splitLines("a\nx\nc\nd\ne");
  const auto runs = diffLines(a, b);
  EXPECT_EQ(runs, (std::vector<DiffRun>{{Kind::Equal, 0, 0, 1},
                                        {Kind::Removed, 1, 1, 1},
                                        {Kind::Added, 2, 1, 1},
                                        {Kind::Equal, 2, 2, 2},
                                        {Kind::Added, 4, 4, 1}}));
  EXPECT_EQ(diffLines(a, a), (std::vector<DiffRun>{{Kind::Equal, 0, 0, 4}}));
  EXPECT_EQ(splitLines("").size(), 1u);
}

TEST(LineDiff, MinimalOnRandomTexts) {
  std::mt19937 random(3);
  const std::vector<std::string> words = {"a", "b", "c", "d"};
  for (int round = 0; round < 300; ++round) {
    std::vector<std::string> sa(random() % 12), sb(random() % 12);
    for (auto& s : sa) s = words[random() % words.size()];
    for (auto& s : sb) s = words[random() % words.size()];
    const Lines a(sa.begin(), sa.end()), b(sb.begin(), sb.end());
    const auto runs = diffLines(a, b);
    ASSERT_EQ(apply(a, b, runs), b) << "round " << round;
    EXPECT_EQ(changed(runs), int(a.size() + b.size()) - 2 * lcs(a, b)) << "round " << round;
  }
}

TEST(LineDiff, PastTheEditLimitStillCorrect) {
  std::vector<std::string> sa, sb;
  for (int i = 0; i < 50; ++i) sa.push_back("old" + std::to_string(i)), sb.push_back("new" + std::to_string(i));
  const Lines a(sa.begin(), sa.end()), b(sb.begin(), sb.end());
  const auto runs = diffLines(a, b, 10);
  EXPECT_EQ(apply(a, b, runs), b);
}

}  // namespace
