#pragma once
// Whole-process timings for `bench startup`: a program started as a user
// would start it, timed from just before posix_spawn to its exit (or to the
// moment a condition on its output holds), with the CPU it used from wait4.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "base/result.h"

namespace ps::bench {

struct ProcessTime {
  double wallMs = 0.0;
  double cpuMs = 0.0;  // user + system, the process and its waited-for children
};

struct ProcessSpec {
  std::vector<std::string> argv;
  std::vector<std::string> extraEnv;  // "NAME=value", added to this process's environment
  std::string stderrFile;             // where its stderr goes, to quote on failure
  // Empty: timed to exit, which must be status 0. Else polled every
  // millisecond; the time is when it first returns true, and the process is
  // then killed (a window that would otherwise run on).
  std::function<bool()> doneWhen;
  std::chrono::milliseconds timeout{60000};
};

Result<ProcessTime> timeProcess(const ProcessSpec& spec);

}  // namespace ps::bench
