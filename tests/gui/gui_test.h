#pragma once
// What every GUI test shares besides the session itself: the rule for a
// machine that cannot show a window, and waiting for what the window does.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>

#include "gui_session.h"

namespace ps::test {

inline bool underCi() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// Polls done every 200 ms until it holds or the timeout passes; false then.
inline bool waitFor(const std::function<bool()>& done, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

}  // namespace ps::test

// For a test body or SetUp: skips where no window can be shown, except under
// CI=true, where CI always has Xvfb, so a missing GUI is a failure instead.
// A macro because GTEST_SKIP and FAIL return from the function they are in.
#define PS_REQUIRE_GUI()                                                          \
  do {                                                                            \
    if (auto why_ = ::ps::test::GuiSession::unavailableReason()) {                \
      if (::ps::test::underCi()) FAIL() << "CI has no GUI: " << *why_;            \
      GTEST_SKIP() << *why_;                                                      \
    }                                                                             \
  } while (0)
