// docs/figures.sh renders every figure of docs/ and of the README's gallery;
// the committed images in docs/images/ must be its output. The script runs
// here into a fresh folder with this build's program first on PATH, and each
// image it writes is compared with the committed one: every channel of every
// pixel within 2/255 (llvmpipe renders the same bytes run after run; the
// margin is for another Mesa's rounding). A figure the script no longer
// makes, or one it makes that is not committed, fails too.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "gl_fixture.h"
#include "io/image_io.h"

namespace {

namespace fs = std::filesystem;

std::set<std::string> pngsIn(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".png") names.insert(entry.path().filename().string());
  return names;
}

TEST(Figures, TheScriptRemakesEveryCommittedFigure) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path out = fs::temp_directory_path() / ("ps_figures_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path program(PS_APP_BINARY);
  const std::string command = "PATH='" + program.parent_path().string() + "':\"$PATH\" '" +
                              ps::test::sourcePath("docs/figures.sh").string() + "' '" + out.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const fs::path committed = ps::test::sourcePath("docs/images");
  std::set<std::string> expected = pngsIn(committed);
  expected.erase("flat_normals.png");  // an input of the script, not a figure
  EXPECT_EQ(pngsIn(out), expected) << "the script's figures and docs/images/ differ in their names";
  for (const std::string& name : expected) {
    SCOPED_TRACE(name);
    const auto made = ps::io::loadImage(out / name);
    const auto kept = ps::io::loadImage(committed / name);
    ASSERT_TRUE(made) << made.error();
    ASSERT_TRUE(kept) << kept.error();
    ASSERT_EQ(made->width, kept->width);
    ASSERT_EQ(made->height, kept->height);
    ASSERT_EQ(made->channels, kept->channels);
    double worst = 0.0;
    for (std::size_t i = 0; i < made->pixels.size(); ++i)
      worst = std::max(worst, double(std::abs(made->pixels[i] - kept->pixels[i])));
    EXPECT_LE(worst, 2.0 / 255.0 + 1e-6) << "remade, the figure differs from the committed one";
  }
  std::error_code ec;
  if (!HasFailure()) fs::remove_all(out, ec);
}

}  // namespace
