// Where the IDE's fonts are found: Debian's package paths first, then
// fontconfig, which must not pass off another family as the one asked for.
#include <gtest/gtest.h>

#include "temp_dir.h"
#include "ui/font_files.h"

namespace {

namespace fs = std::filesystem;
using namespace ps::ui;

TEST(FontFiles, ThePackagePathThatExistsWins) {
  ps::test::TempDir dir("font_files");
  const fs::path file = dir.write("fonts", "Some-Font.ttf", "ttf");
  FontRequest request{"NoSuchFamilyForTests", "", {dir / "absent.ttf", dir / "fonts", file}, "fonts-none"};
  // A folder of the right name is not a font file.
  EXPECT_EQ(findPackagedFont(request), file);
  EXPECT_EQ(findFont(request), file);
  request.packagePaths = {dir / "absent.ttf"};
  EXPECT_FALSE(findPackagedFont(request).has_value());
}

TEST(FontFiles, FontconfigsNearestMatchOfAnotherFamilyIsNotFound) {
  // fontconfig answers every request with something (DejaVu Sans here).
  const FontRequest missing{"NoSuchFamilyForTests", "", {}, "fonts-none"};
  EXPECT_FALSE(findFontconfigFont(missing).has_value());
  EXPECT_FALSE(findFont(missing).has_value());
  FontRequest wrongStyle = codeFontRequest();
  wrongStyle.style = "NoSuchStyleForTests";
  EXPECT_FALSE(findFontconfigFont(wrongStyle).has_value());
}

// setup.sh installs both packages, so on a machine it has set up both fonts
// are at their packages' paths, and fontconfig finds them by name too.
TEST(FontFiles, TheIdesFontsAreInstalledAndFontconfigKnowsThem) {
  for (const FontRequest& request : {uiFontRequest(), codeFontRequest()}) {
    SCOPED_TRACE(request.family);
    const auto packaged = findPackagedFont(request);
    ASSERT_TRUE(packaged.has_value()) << missingFontMessage(request);
    const auto byName = findFontconfigFont(FontRequest{request.family, request.style, {}, request.package});
    ASSERT_TRUE(byName.has_value());
    EXPECT_EQ(fs::canonical(*byName), fs::canonical(*packaged));
  }
}

TEST(FontFiles, TheMissingFontMessageNamesTheFontAndItsPackage) {
  const std::string m = missingFontMessage(uiFontRequest());
  EXPECT_NE(m.find("Roboto Medium"), std::string::npos) << m;
  EXPECT_NE(m.find("fonts-roboto-unhinted"), std::string::npos) << m;
  EXPECT_NE(m.find("built-in font"), std::string::npos) << m;
}

}  // namespace
