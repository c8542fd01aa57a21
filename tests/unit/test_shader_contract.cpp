// The shader contract (render/shader_contract.h) against its documentation:
// shaders/README.md's attribute and uniform tables must list exactly the
// contract's rows, in its order, cell for cell. Also what the uniform table
// takes from the contract (its app-fed names, defaults and groups).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render/shader_contract.h"
#include "uniforms/uniform_groups.h"

namespace {

using Row = std::vector<std::string>;

std::string trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(' ');
  if (begin == std::string::npos) return {};
  return s.substr(begin, s.find_last_not_of(' ') - begin + 1);
}

// "| a | b |" as {"a", "b"}.
Row cells(const std::string& line) {
  Row out;
  std::size_t start = 1;
  for (std::size_t bar = line.find('|', start); bar != std::string::npos; bar = line.find('|', start)) {
    out.push_back(trimmed(line.substr(start, bar - start)));
    start = bar + 1;
  }
  return out;
}

// The body rows of the Markdown table whose header row is `header`; a
// failure when the README has no such table.
std::vector<Row> readmeTable(const std::string& header) {
  std::ifstream file(PS_SOURCE_DIR "/shaders/README.md");
  EXPECT_TRUE(file) << "cannot read shaders/README.md";
  std::vector<Row> rows;
  std::string line;
  bool found = false;
  while (std::getline(file, line)) {
    if (!found) {
      found = line == header;
      if (found) std::getline(file, line);  // the | --- | separator
      continue;
    }
    if (!line.starts_with("|")) break;
    rows.push_back(cells(line));
  }
  EXPECT_TRUE(found) << "shaders/README.md has no table headed " << header;
  return rows;
}

std::string code(std::string_view s) { return "`" + std::string(s) + "`"; }

std::string joined(const std::vector<double>& values) {
  std::string out;
  for (double v : values) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", v);
    out += (out.empty() ? "" : ", ") + std::string(buffer);
  }
  return out;
}

std::string describe(const Row& row) {
  std::string out;
  for (const auto& c : row) out += "| " + c + " ";
  return out + "|";
}

void expectSameRows(const std::vector<Row>& readme, const std::vector<Row>& contract) {
  for (std::size_t i = 0; i < std::max(readme.size(), contract.size()); ++i) {
    if (i >= readme.size()) {
      ADD_FAILURE() << "shaders/README.md lacks the contract's row " << describe(contract[i]);
    } else if (i >= contract.size()) {
      ADD_FAILURE() << "shaders/README.md lists a row the contract does not have: " << describe(readme[i]);
    } else {
      EXPECT_EQ(readme[i], contract[i]) << "README: " << describe(readme[i]) << "\ncontract: " << describe(contract[i]);
    }
  }
}

TEST(ShaderContract, TheReadmeListsExactlyItsAttributes) {
  std::vector<Row> expected;
  for (const auto& a : ps::render::contractAttributes()) {
    expected.push_back({std::to_string(a.location), code(a.name), code(a.type), std::string(a.meaning)});
  }
  ASSERT_FALSE(expected.empty());
  expectSameRows(readmeTable("| location | name | type | meaning |"), expected);
}

TEST(ShaderContract, TheReadmeListsExactlyItsUniforms) {
  const auto params = ps::render::defaultSceneParams();
  std::vector<Row> expected;
  for (const auto& u : ps::render::contractUniforms()) {
    const std::string setBy = u.setBy == ps::render::SetBy::Program
                                  ? "the app"
                                  : "you, from " + code(joined(ps::render::paramValue(u, params)));
    expected.push_back({std::string(u.group), code(u.name), code(u.type), setBy, std::string(u.meaning)});
  }
  ASSERT_FALSE(expected.empty());
  expectSameRows(readmeTable("| group | name | type | set by | meaning |"), expected);
}

TEST(ShaderContract, RowsAreWellFormed) {
  std::vector<std::string_view> names;
  for (const auto& u : ps::render::contractUniforms()) {
    SCOPED_TRACE(std::string(u.name));
    EXPECT_EQ(std::count(names.begin(), names.end(), u.name), 0) << "named twice";
    names.push_back(u.name);
    EXPECT_EQ(ps::render::findContractUniform(u.name), &u);
    if (u.setBy == ps::render::SetBy::Program) {
      EXPECT_NE(u.setFromFrame, nullptr);
      EXPECT_EQ(u.fromParams, nullptr);
    } else {
      // The table's defaults and the renderer's fallback take User rows as floats.
      ASSERT_NE(u.fromParams, nullptr);
      EXPECT_EQ(u.setFromFrame, nullptr);
      const std::size_t n = u.fromParams(ps::render::defaultSceneParams()).size();
      EXPECT_EQ(u.type, n == 1 ? "float" : "vec" + std::to_string(n));
    }
  }
  EXPECT_EQ(ps::render::findContractUniform("noSuchUniform"), nullptr);
  // A group's rows are next to each other, so the panel can list them in
  // the contract's order.
  std::vector<std::string_view> groups;
  for (const auto& u : ps::render::contractUniforms()) {
    if (!groups.empty() && groups.back() == u.group) continue;
    EXPECT_EQ(std::count(groups.begin(), groups.end(), u.group), 0) << u.group << " is split";
    groups.push_back(u.group);
  }
}

TEST(ShaderContract, TheUniformTableTakesItsNamesAndDefaultsFromIt) {
  const auto defaults = ps::live::appDefaultValues();
  std::size_t users = 0, programs = 0;
  for (const auto& u : ps::render::contractUniforms()) {
    const std::string name(u.name);
    SCOPED_TRACE(name);
    const bool program = u.setBy == ps::render::SetBy::Program;
    EXPECT_EQ(ps::live::isAppFed(name), program);
    EXPECT_EQ(ps::live::defaultGroup(name), u.group);
    if (program) {
      ++programs;
      EXPECT_EQ(defaults.count(name), 0u);
    } else {
      ++users;
      ASSERT_EQ(defaults.count(name), 1u);
      EXPECT_EQ(defaults.at(name), ps::render::paramValue(u, ps::render::defaultSceneParams()));
    }
  }
  EXPECT_EQ(ps::live::appFedNames().size(), programs);
  EXPECT_EQ(defaults.size(), users);
  EXPECT_FALSE(ps::live::isAppFed("myOwnUniform"));
  EXPECT_EQ(ps::live::defaultGroup("myOwnUniform"), ps::live::kGroupOther);
}

}  // namespace
