#pragma once
// Exit statuses, the same for every subcommand.
namespace ps::cli {

inline constexpr int kExitOk = 0;
// The machine cannot do the job (no GL context): not the user's input.
inline constexpr int kExitEnvironment = 1;
// Something the user can fix: a missing or unreadable file, a shader that
// does not compile or link, a bad option.
inline constexpr int kExitInput = 2;

}  // namespace ps::cli
