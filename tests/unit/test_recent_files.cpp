// File > Open Recent's list and View > UI scale's choice, as kept in the
// config folder: order, limit, atomic saves, and files that are missing or
// corrupt (an empty list and a message, never a crash).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "temp_dir.h"
#include "ui/recent_files.h"
#include "ui/ui_scale.h"

namespace {

namespace fs = std::filesystem;
using namespace ps::ui;

TEST(RecentFiles, NewestFirstWithoutDuplicatesAndAtMostTen) {
  RecentFiles recent;
  for (int i = 0; i < 12; ++i) recent.add("/tmp/f" + std::to_string(i) + ".frag");
  recent.add("/tmp/f5.frag");
  ASSERT_EQ(recent.files().size(), RecentFiles::kMax);
  EXPECT_EQ(recent.files()[0], "/tmp/f5.frag");
  EXPECT_EQ(recent.files()[1], "/tmp/f11.frag");
  EXPECT_EQ(recent.files()[9], "/tmp/f2.frag");  // f0 and f1 fell off the end
  recent.add("relative.vert");
  EXPECT_EQ(recent.files()[0], fs::current_path() / "relative.vert");
}

TEST(RecentFiles, SavedListLoadsBackAndLeavesNoTemporaryFile) {
  ps::test::TempDir dir("recent_files");
  RecentFiles recent;
  recent.add("/a/one.frag");
  recent.add("/a/two.vert");
  const fs::path file = dir / "recent.json";
  ASSERT_TRUE(recent.save(file).ok());
  std::string message = "stale";
  const RecentFiles loaded = RecentFiles::load(file, &message);
  EXPECT_TRUE(message.empty()) << message;
  EXPECT_EQ(loaded.files(), recent.files());
  EXPECT_EQ(dir.names(), std::vector<std::string>{"recent.json"});
}

TEST(RecentFiles, MissingFileIsAnEmptyListWithoutAMessage) {
  ps::test::TempDir dir("recent_files");
  std::string message;
  EXPECT_TRUE(RecentFiles::load(dir / "recent.json", &message).files().empty());
  EXPECT_TRUE(message.empty());
}

TEST(RecentFiles, CorruptFilesAreAnEmptyListAndAMessage) {
  ps::test::TempDir dir("recent_files");
  for (const char* text : {"{\"recent\": [", "[1, 2]", "{\"recent\": 3}", "", "\x01\x02"}) {
    const fs::path file = dir.write("", "recent.json", text);
    std::string message;
    EXPECT_TRUE(RecentFiles::load(file, &message).files().empty()) << text;
    EXPECT_NE(message.find("recent.json"), std::string::npos) << "for \"" << text << "\": " << message;
  }
  // Entries that are not names are skipped, the rest kept.
  std::string message;
  const auto mixed = RecentFiles::fromJson(R"({"recent": ["/x.frag", 7, "", "/x.frag", "/y.vert"]})", &message);
  EXPECT_TRUE(message.empty());
  EXPECT_EQ(mixed.files(), (std::vector<fs::path>{"/x.frag", "/y.vert"}));
}

TEST(UiScale, MatchMonitorFollowsTheContentScaleAndAFactorIsFixed) {
  EXPECT_FLOAT_EQ(effectiveUiScale({}, 2.0f), 2.0f);
  EXPECT_FLOAT_EQ(effectiveUiScale({false, 1.25f}, 2.0f), 1.25f);
  EXPECT_FLOAT_EQ(effectiveUiScale({}, 100.0f), kMaxUiScale);
  EXPECT_FLOAT_EQ(effectiveUiScale({}, 0.0f), kMinUiScale);
}

TEST(UiScale, ForcedContentScaleFromTheEnvironment) {
  EXPECT_FALSE(forcedContentScale(nullptr)->has_value());
  EXPECT_FALSE(forcedContentScale("")->has_value());
  EXPECT_FLOAT_EQ(forcedContentScale("2")->value(), 2.0f);
  EXPECT_FLOAT_EQ(forcedContentScale("1.5")->value(), 1.5f);
  EXPECT_FALSE(forcedContentScale("two"));
  EXPECT_FALSE(forcedContentScale("2x"));
  EXPECT_FALSE(forcedContentScale("9"));
}

TEST(UiScale, ChoiceRoundTripsAndCorruptFilesMatchTheMonitor) {
  ps::test::TempDir dir("ui_scale");
  const fs::path file = dir / "ui_scale.json";
  std::string message;
  EXPECT_EQ(loadUiScale(file, &message), UiScaleChoice{});
  EXPECT_TRUE(message.empty());
  ASSERT_TRUE(saveUiScale(file, {false, 1.5f}).ok());
  EXPECT_EQ(loadUiScale(file, &message), (UiScaleChoice{false, 1.5f}));
  ASSERT_TRUE(saveUiScale(file, {}).ok());
  EXPECT_EQ(loadUiScale(file, &message), UiScaleChoice{});
  for (const char* text : {"{\"scale\": 40}", "{\"scale\": \"big\"}", "nonsense"}) {
    dir.write("", "ui_scale.json", text);
    EXPECT_EQ(loadUiScale(file, &message), UiScaleChoice{}) << text;
    EXPECT_NE(message.find("ui_scale.json"), std::string::npos) << text << ": " << message;
  }
}

}  // namespace
