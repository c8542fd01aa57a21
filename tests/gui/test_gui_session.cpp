// The harness itself: when the program ends, GuiSession's log says how, so a
// test that fails because the program is gone tells a crash (a signal, with
// no words of its own) from a refusal (an exit code, after its message).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "gui_test.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(GuiSessionHarness, ARefusalShowsItsExitCode) {
  PS_REQUIRE_GUI();
  const fs::path dir = freshDir("ps-session-refusal");
  GuiSession app(dir, {"no-such.vert", "no-such.frag"});
  EXPECT_FALSE(app.hasWindow());
  EXPECT_TRUE(app.waitForExit(std::chrono::seconds(10)));
  const std::string log = app.log();
  EXPECT_NE(log.find("cannot find no-such.vert"), std::string::npos) << log;
  EXPECT_NE(log.find("[GuiSession: the program ended with exit code 2]"), std::string::npos) << log;
  fs::remove_all(dir);
}

TEST(GuiSessionHarness, ACrashShowsItsSignal) {
  PS_REQUIRE_GUI();
  const fs::path dir = freshDir("ps-session-crash");
  GuiSession app(dir, {});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  EXPECT_EQ(app.log().find("[GuiSession:"), std::string::npos) << "a running program has no end line";
  ASSERT_EQ(kill(app.pid(), SIGKILL), 0);
  ASSERT_TRUE(app.waitForExit(std::chrono::seconds(10)));
  const std::string log = app.log();
  EXPECT_NE(log.find("[GuiSession: the program was killed by signal 9 (Killed)]"), std::string::npos) << log;
  fs::remove_all(dir);
}

// A capture of a program that has ended fails at once and says why: import,
// given a window that has gone, waits for a click instead, and the tier once
// hung so until ctest killed it.
TEST(GuiSessionHarness, ACaptureAfterTheProgramEndedFailsAtOnce) {
  PS_REQUIRE_GUI();
  const fs::path dir = freshDir("ps-session-capture");
  GuiSession app(dir, {});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(app.capture(dir / "alive.png"));
  ASSERT_EQ(kill(app.pid(), SIGKILL), 0);
  // Not waited on by the test: capture() itself must notice.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(app.capture(dir / "gone.png"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_FALSE(app.running());
  EXPECT_NE(app.log().find("killed by signal 9"), std::string::npos) << app.log();
  fs::remove_all(dir);
}
