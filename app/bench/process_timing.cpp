#include "bench/process_timing.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace ps::bench {

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double cpuMsOf(const rusage& usage) {
  const auto tv = [](const timeval& t) { return double(t.tv_sec) * 1000.0 + double(t.tv_usec) / 1000.0; };
  return tv(usage.ru_utime) + tv(usage.ru_stime);
}

std::string tail(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  return s.size() > 600 ? "..." + s.substr(s.size() - 600) : s;
}

std::string commandLine(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

}  // namespace

Result<ProcessTime> timeProcess(const ProcessSpec& spec) {
  std::vector<char*> args;
  for (const auto& a : spec.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  for (const auto& e : spec.extraEnv) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, spec.stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const Clock::time_point start = Clock::now();
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return fail("cannot start " + spec.argv[0] + ": " + std::strerror(spawned));

  int status = 0;
  rusage usage{};
  ProcessTime time;
  if (spec.doneWhen) {
    while (!spec.doneWhen()) {
      if (::wait4(pid, &status, WNOHANG, &usage) == pid)
        return fail(commandLine(spec.argv) + " ended before it was done: " + tail(spec.stderrFile));
      if (Clock::now() - start > spec.timeout) {
        ::kill(pid, SIGKILL);
        ::wait4(pid, &status, 0, &usage);
        return fail(commandLine(spec.argv) + " was not done in time: " + tail(spec.stderrFile));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    time.wallMs = ms(Clock::now() - start);
    ::kill(pid, SIGKILL);
    ::wait4(pid, &status, 0, &usage);
    time.cpuMs = cpuMsOf(usage);
    return time;
  }
  if (::wait4(pid, &status, 0, &usage) != pid) return fail("lost " + spec.argv[0] + ": " + std::strerror(errno));
  time.wallMs = ms(Clock::now() - start);
  time.cpuMs = cpuMsOf(usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return fail(commandLine(spec.argv) + " failed (status " + std::to_string(status) + "): " + tail(spec.stderrFile));
  return time;
}

}  // namespace ps::bench
