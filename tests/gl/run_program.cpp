#include "run_program.h"

#include <sys/wait.h>

#include <cstdio>

#include <gtest/gtest.h>

namespace ps::test {

namespace {
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

namespace {

RunResult runCommand(const std::string& command) {
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return r;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  return r;
}

}  // namespace

RunResult runProgram(const std::vector<std::string>& args) { return runProgramWrapped("", args); }

RunResult runProgramWrapped(const std::string& wrapper, const std::vector<std::string>& args) {
  std::string command = (wrapper.empty() ? "" : wrapper + " ") + shellQuote(PS_APP_BINARY);
  for (const auto& a : args) command += " " + shellQuote(a);
  return runCommand(command + " 2>&1");
}

RunResult runBinary(const std::string& binary, const std::vector<std::string>& args) {
  std::string command = shellQuote(binary);
  for (const auto& a : args) command += " " + shellQuote(a);
  return runCommand(command + " 2>&1");
}

RunResult runProgramInBash(const std::string& arguments) {
  return runCommand("bash -c " + shellQuote(shellQuote(PS_APP_BINARY) + " " + arguments) + " 2>&1");
}

}  // namespace ps::test
