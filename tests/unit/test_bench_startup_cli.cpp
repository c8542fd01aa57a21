// `bench startup` on the command line: its options reach the command, and a
// bad run count is a usage error.
#include <gtest/gtest.h>

#include <variant>
#include <vector>

#include "cli/options.h"

namespace {

ps::cli::ParseOutcome parse(std::initializer_list<const char*> args) {
  std::vector<const char*> argv{"ProgrammableShading"};
  argv.insert(argv.end(), args);
  return ps::cli::parseCommandLine(int(argv.size()), argv.data());
}

TEST(CliBenchStartup, OptionsReachTheCommand) {
  const auto plain = parse({"bench", "startup"});
  ASSERT_TRUE(plain.command.has_value()) << plain.error;
  const auto* defaults = std::get_if<ps::cli::BenchStartupOptions>(&*plain.command);
  ASSERT_NE(defaults, nullptr);
  EXPECT_EQ(defaults->runs, 10);
  EXPECT_TRUE(defaults->program.empty());

  const auto given = parse({"bench", "startup", "--runs", "3", "--json", "s.json", "--program", "/old/ProgrammableShading"});
  ASSERT_TRUE(given.command.has_value()) << given.error;
  const auto* options = std::get_if<ps::cli::BenchStartupOptions>(&*given.command);
  ASSERT_NE(options, nullptr);
  EXPECT_EQ(options->runs, 3);
  EXPECT_EQ(options->json, "s.json");
  EXPECT_EQ(options->program, "/old/ProgrammableShading");
}

TEST(CliBenchStartup, ARunCountBelowOneIsAUsageError) {
  const auto outcome = parse({"bench", "startup", "--runs", "0"});
  EXPECT_FALSE(outcome.command.has_value());
  EXPECT_EQ(outcome.exitCode, 2);
  EXPECT_NE(outcome.error.find("--runs"), std::string::npos) << outcome.error;
}

}  // namespace
