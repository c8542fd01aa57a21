// Files dropped on the window (ui/file_drop.h): what each is, and where it
// goes depending on where it landed.
#include <gtest/gtest.h>

#include <string>

#include "temp_dir.h"
#include "ui/file_drop.h"

namespace {

namespace fs = std::filesystem;
using namespace ps::ui;

TEST(FileDrop, ClassifiesByExtensionIgnoringCase) {
  EXPECT_EQ(classifyDrop("/x/a.FRAG"), DropKind::Shader);
  EXPECT_EQ(classifyDrop("b.vert"), DropKind::Shader);
  EXPECT_EQ(classifyDrop("lib.glsl"), DropKind::Shader);
  EXPECT_EQ(classifyDrop("n.png"), DropKind::Image);
  EXPECT_EQ(classifyDrop("p.Hdr"), DropKind::Image);
  EXPECT_EQ(classifyDrop("p.tif"), DropKind::Image);
  EXPECT_EQ(classifyDrop("boat.OBJ"), DropKind::Mesh);
  EXPECT_EQ(classifyDrop("notes.txt"), DropKind::Other);
  EXPECT_EQ(classifyDrop("Makefile"), DropKind::Other);
  ps::test::TempDir dir("file_drop");
  fs::create_directories(dir / "shaders.frag");  // a folder, whatever its name
  EXPECT_EQ(classifyDrop(dir / "shaders.frag"), DropKind::Folder);
}

TEST(FileDrop, ShadersOpenAnywhereImagesOnlyOnATextureField) {
  DropTargets targets;
  targets.textureFields[1] = ScreenRect{100, 200, 300, 264};
  const std::vector<fs::path> files{"/s/a.frag", "/i/probe.hdr", "/i/other.png", "/d/readme.md"};
  const auto onProbe = routeDrop(files, 150, 230, targets);
  ASSERT_EQ(onProbe.size(), 4u);
  EXPECT_EQ(onProbe[0].what, DropStep::What::OpenInEditor);
  EXPECT_EQ(onProbe[0].file, "/s/a.frag");
  EXPECT_EQ(onProbe[1].what, DropStep::What::SetTexture);
  EXPECT_EQ(onProbe[1].textureField, 1u);
  EXPECT_EQ(onProbe[2].what, DropStep::What::Message);  // one image per field
  EXPECT_NE(onProbe[2].message.find("other.png"), std::string::npos);
  EXPECT_EQ(onProbe[3].what, DropStep::What::Message);
  EXPECT_NE(onProbe[3].message.find("neither a shader"), std::string::npos) << onProbe[3].message;

  const auto elsewhere = routeDrop(files, 50, 50, targets);
  EXPECT_EQ(elsewhere[0].what, DropStep::What::OpenInEditor);
  EXPECT_EQ(elsewhere[1].what, DropStep::What::Message);
  EXPECT_NE(elsewhere[1].message.find("normal map or light probe"), std::string::npos) << elsewhere[1].message;
  // An OBJ file is drawn wherever it lands.
  const auto mesh = routeDrop({"/m/boat.obj"}, 150, 230, targets);
  ASSERT_EQ(mesh.size(), 1u);
  EXPECT_EQ(mesh[0].what, DropStep::What::SetMesh);
  EXPECT_EQ(mesh[0].file, "/m/boat.obj");
  // The field's rectangle is half open: its right edge is outside.
  EXPECT_EQ(routeDrop({"/i/n.png"}, 300, 230, targets)[0].what, DropStep::What::Message);
}

}  // namespace
