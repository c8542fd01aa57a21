// Idle means idle: with nothing animating and no input, the window draws no
// frames, which shows as (almost) no CPU time used by the process.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "gui_test.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;

namespace {

// utime + stime of a process, in clock ticks (/proc/PID/stat fields 14, 15).
long cpuTicks(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The command name (field 2) may contain spaces; fields are counted after its ')'.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stol(field);
    if (i == 15) stime = std::stol(field);
  }
  return utime + stime;
}

TEST(IdeIdle, NoInputAndNothingAnimatingUsesNoCpu) {
  PS_REQUIRE_GUI();
  const fs::path dir = fs::temp_directory_path() / ("ps-idle-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    // phong.frag does not read time, so nothing on screen changes by itself.
    GuiSession app(dir, {});
    ASSERT_TRUE(app.hasWindow()) << app.log();
    // Start-up (shader compiles, the first frames) takes a while on a loaded
    // machine, so look at consecutive one-second windows until one is quiet.
    // An app that draws continuously never has one.
    long used = -1;
    for (int window = 0; window < 10; ++window) {
      const long before = cpuTicks(app.pid());
      std::this_thread::sleep_for(std::chrono::seconds(1));
      used = cpuTicks(app.pid()) - before;
      ASSERT_GE(before, 0);
      if (used <= 2) break;
    }
    // One frame of the IDE on llvmpipe costs tens of milliseconds (several
    // ticks); a second without frames costs at most a tick of bookkeeping.
    EXPECT_LE(used, 2) << "the idle window used " << used * 10 << " ms of CPU in every second watched";
    // A program that has ended uses no CPU either (and /proc has no ticks
    // for it): that is a failure of its own, with the log to say why.
    ASSERT_TRUE(app.running()) << "the program ended while it should idle; log:\n" << app.log();

    // And the measurement can see frames: moving the mouse over the window
    // makes it draw, which costs CPU.
    const long busyBefore = cpuTicks(app.pid());
    for (int i = 0; i < 10; ++i) app.moveMouse(200 + 20 * i, 200);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_GT(cpuTicks(app.pid()) - busyBefore, 2)
        << "mouse motion drew no frames, so the idle check proves nothing; the program "
        << (app.running() ? "runs" : "has ended") << "; log:\n"
        << app.log();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
