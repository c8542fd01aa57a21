#pragma once
// Runs the real ProgrammableShading binary (PS_APP_BINARY) with arguments,
// for the tests of its command line.
#include <string>
#include <vector>

namespace ps::test {

struct RunResult {
  int exitCode = -1;   // -1 when the program did not exit normally
  std::string output;  // stdout and stderr together
};

// Each argument is quoted for the shell, so paths with spaces pass whole.
RunResult runProgram(const std::vector<std::string>& args);

// Another binary of the build (the travelling ProgrammableShadingBench),
// run the same way.
RunResult runBinary(const std::string& binary, const std::vector<std::string>& args);

// The same, behind a command that changes how it runs ("setpriv --reuid=...
// --", say); `wrapper` is shell text, the arguments are quoted.
RunResult runProgramWrapped(const std::string& wrapper, const std::vector<std::string>& args);

// Runs "PS_APP_BINARY <arguments>" through bash, for what only a shell makes:
// process substitution (<(cat x)), pipes into /dev/stdin. The arguments are
// bash text, not quoted here.
RunResult runProgramInBash(const std::string& arguments);

}  // namespace ps::test
