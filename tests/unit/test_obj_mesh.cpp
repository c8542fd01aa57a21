// Loading Wavefront OBJ text (render/obj_mesh.h, live/mesh_file.h): what the
// file gives is kept, what it lacks is made (smooth normals, tangents from
// the uvs or a fallback frame), polygons of any size become triangles, and a
// bad file is refused in words with its name and line.
#include "render/obj_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "live/mesh_file.h"
#include "mesh_checks.h"
#include "render/shapes.h"
#include "temp_dir.h"

namespace {

using ps::render::MeshData;
using ps::render::parseObj;

MeshData load(const std::string& text, bool fit = true) {
  auto parsed = parseObj(text, "t.obj", {fit, {}});
  EXPECT_TRUE(parsed) << parsed.error();
  return parsed ? parsed->mesh : MeshData{};
}

std::string errorOf(const std::string& text, const ps::render::ObjLimits& limits = {}) {
  auto parsed = parseObj(text, "bad.obj", {true, limits});
  EXPECT_FALSE(parsed) << "accepted:\n" << text;
  return parsed ? std::string() : parsed.error();
}

double signedVolume(const MeshData& mesh) {
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    volume += glm::dot(glm::dvec3(mesh.vertices[mesh.indices[t]].position),
                       glm::cross(glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position),
                                  glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position))) /
              6.0;
  return volume;
}

double area(const MeshData& mesh) {
  double sum = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position), b(mesh.vertices[mesh.indices[t + 1]].position),
        c(mesh.vertices[mesh.indices[t + 2]].position);
    sum += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return sum;
}

// An OBJ of the built-in sphere's positions and uvs, without normals. As a
// modelling program would write it, each place is one position: the seam's
// and the poles' vertices share theirs, and only their uvs differ.
std::string sphereObj() {
  const MeshData sphere = ps::render::makeSphere(32, 16);
  std::ostringstream out;
  out.precision(9);
  std::vector<std::size_t> positionOf;
  std::vector<glm::vec3> places;
  for (const auto& v : sphere.vertices) {
    std::size_t at = 0;
    while (at < places.size() && glm::length(places[at] - v.position) > 1e-5f) ++at;
    if (at == places.size()) {
      places.push_back(v.position);
      out << "v " << v.position.x << " " << v.position.y << " " << v.position.z << "\n";
    }
    positionOf.push_back(at + 1);
  }
  for (const auto& v : sphere.vertices) out << "vt " << v.uv.x << " " << v.uv.y << "\n";
  for (std::size_t t = 0; t < sphere.indices.size(); t += 3) {
    out << "f";
    for (int k = 0; k < 3; ++k) out << " " << positionOf[sphere.indices[t + k]] << "/" << sphere.indices[t + k] + 1;
    out << "\n";
  }
  return out.str();
}

TEST(ObjMesh, TheBoatAssetLoadsOutwardFacingWithFramesAndThePlanesSize) {
  auto boat = ps::live::loadObjFile(PS_SOURCE_DIR "/assets/meshes/boat.obj");
  ASSERT_TRUE(boat) << boat.error();
  EXPECT_TRUE(boat->warnings.empty()) << boat->warnings.front();
  // 48 hull quads, a deck of 18 corners, a transom of 7, a cabin of 6 quads.
  EXPECT_EQ(boat->mesh.indices.size(), std::size_t(3) * (48 * 2 + 16 + 5 + 6 * 2));
  // The bow comes to a point, where a smooth normal bends far from its triangles.
  ps::test::expectShaderFrames(boat->mesh, "boat.obj", 0.5f);
  EXPECT_GT(signedVolume(boat->mesh), 0.0) << "the boat is inside out";
  const auto e = ps::test::extentOf(boat->mesh);
  EXPECT_NEAR(std::max({e.hi.x - e.lo.x, e.hi.y - e.lo.y, e.hi.z - e.lo.z}), 2.0f, 1e-5f);
  EXPECT_NEAR(glm::length(e.hi + e.lo), 0.0f, 1e-5f);
}

TEST(ObjMesh, MadeNormalsOnASphereAreRadialAndTangentsFollowTheUvs) {
  const MeshData sphere = load(sphereObj(), false);
  ASSERT_FALSE(sphere.vertices.empty());
  for (const auto& v : sphere.vertices) {
    ASSERT_GT(glm::length(v.position), 0.5f);
    EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.995f) << "a made normal is not radial";
  }
  ps::test::expectShaderFrames(sphere, "sphere.obj", 0.9f);
}

TEST(ObjMesh, ACubesFileNormalsAreKeptSoItsFacesStayFlat) {
  const std::string cube =
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "vn 0 0 -1\nvn 0 0 1\nvn -1 0 0\nvn 1 0 0\nvn 0 -1 0\nvn 0 1 0\n"
      "f 2/1/1 1/2/1 4/3/1 3/4/1\nf 5/1/2 6/2/2 7/3/2 8/4/2\nf 1/1/3 5/2/3 8/3/3 4/4/3\n"
      "f 6/1/4 2/2/4 3/3/4 7/4/4\nf 1/1/5 2/2/5 6/3/5 5/4/5\nf 8/1/6 7/2/6 3/3/6 4/4/6\n";
  const MeshData mesh = load(cube, false);
  EXPECT_EQ(mesh.vertices.size(), 24u) << "one vertex per corner of each face";
  EXPECT_EQ(mesh.indices.size(), 36u);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::vec3 n = mesh.vertices[mesh.indices[t]].normal;
    for (int k = 1; k < 3; ++k) EXPECT_EQ(mesh.vertices[mesh.indices[t + k]].normal, n) << "a face bends";
    EXPECT_NEAR(glm::dot(mesh.vertices[mesh.indices[t]].position, n), 1.0f, 1e-6f) << "a normal not its face's";
  }
  ps::test::expectShaderFrames(mesh, "cube.obj", 0.9999f);
  EXPECT_GT(signedVolume(mesh), 7.9);
}

TEST(ObjMesh, PolygonsOfAnySizeAreTriangulatedConcaveOnesToo) {
  // An L of area 3 with six corners, and a convex hexagon, counted backwards.
  const MeshData l = load("v 0 0 0\nv 2 0 0\nv 2 0 -1\nv 1 0 -1\nv 1 0 -2\nv 0 0 -2\nf 1 2 3 4 5 6\n", false);
  EXPECT_EQ(l.indices.size(), 12u);
  EXPECT_NEAR(area(l), 3.0, 1e-6);
  for (const auto& v : l.vertices) EXPECT_NEAR(v.normal.y, 1.0f, 1e-6f);
  std::string hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon += "v " + std::to_string(std::cos(k * 1.0471976)) + " " + std::to_string(std::sin(k * 1.0471976)) + " 0\n";
  const MeshData h = load(hexagon + "f -6 -5 -4 -3 -2 -1\n", false);
  EXPECT_EQ(h.indices.size(), 12u);
  EXPECT_NEAR(area(h), 1.5 * std::sqrt(3.0), 1e-4);
}

TEST(ObjMesh, WithoutUvsTangentsComeFromAFallbackFrameWithAWarning) {
  auto parsed = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n", "tet.obj");
  ASSERT_TRUE(parsed) << parsed.error();
  ASSERT_EQ(parsed->warnings.size(), 1u);
  EXPECT_NE(parsed->warnings[0].find("tet.obj: no uvs"), std::string::npos) << parsed->warnings[0];
  for (const auto& v : parsed->mesh.vertices) {
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
    EXPECT_EQ(v.tangent.w, 1.0f);
  }
}

TEST(ObjMesh, MirroredUvsGiveTheTangentANegativeW) {
  // The plane's layout (u along +x, v along -z), then u mirrored.
  const std::string quad = "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvn 0 1 0\n";
  const MeshData plain = load(quad + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
  const MeshData mirrored = load(quad + "vt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n");
  for (const auto& v : plain.vertices) EXPECT_EQ(v.tangent, glm::vec4(1, 0, 0, 1));
  for (const auto& v : mirrored.vertices) EXPECT_EQ(v.tangent, glm::vec4(-1, 0, 0, -1));
  ps::test::expectShaderFrames(mirrored, "mirrored.obj", 0.9999f);
}

TEST(ObjMesh, NoFitKeepsTheFilesUnits) {
  const std::string far = "v 10 20 30\nv 14 20 30\nv 10 22 30\nf 1 2 3\n";
  const MeshData kept = load(far, false);
  EXPECT_EQ(kept.vertices[1].position, glm::vec3(14, 20, 30));
  const MeshData fitted = load(far, true);
  EXPECT_EQ(fitted.vertices[0].position, glm::vec3(-1, -0.5f, 0));
  EXPECT_EQ(fitted.vertices[1].position, glm::vec3(1, -0.5f, 0));
}

TEST(ObjMesh, BadFilesAreRefusedWithTheirNameAndLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(errorOf(tri + "f 1 2 9\n"), "bad.obj:4: position index 9 names none of the file's 3 positions");
  EXPECT_EQ(errorOf(tri + "f 1 2 -4\n"), "bad.obj:4: position index -4 names none of the file's 3 positions so far");
  EXPECT_EQ(errorOf(tri + "f 1 2 0\n"), "bad.obj:4: '0' is not a position index (1, 2, ... or -1, -2, ...)");
  EXPECT_EQ(errorOf(tri + "f 1 2 2147483648\n"),
            "bad.obj:4: position index 2147483648 names none of the file's 3 positions");
  EXPECT_NE(errorOf(tri + "f 1 2 99999999999999999999999\n").find("bad.obj:4: '9999"), std::string::npos);
  EXPECT_EQ(errorOf(tri + "vt 0 0\nf 1/1 2/2 3/1\n"), "bad.obj:5: uv index 2 names none of the file's 1 uvs");
  EXPECT_EQ(errorOf(tri + "f 1//1 2//1 3//1\n"), "bad.obj:4: normal index 1 names none of the file's 0 normals");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 zero 0\n"), "bad.obj:2: 'zero' is not a finite number");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 nan 0\n"), "bad.obj:2: 'nan' is not a finite number");
  EXPECT_EQ(errorOf("v 0 0\n"), "bad.obj:1: position needs 3 numbers");
  EXPECT_EQ(errorOf(tri + "f 1 2\n"), "bad.obj:4: a face needs at least 3 corners, this one has 2");
  std::string big = "f";
  for (int k = 0; k < 300; ++k) big += " 1";
  EXPECT_EQ(errorOf(tri + big + "\n"), "bad.obj:4: a face of 300 corners; this program reads at most 256");
  ps::render::ObjLimits small;
  small.maxTriangles = 2;
  EXPECT_EQ(errorOf(tri + "f 1 2 3\nf 1 2 3\nf 1 2 3\n", small), "bad.obj:6: more than 2 triangles, the most this program reads");
  small.maxElements = 2;
  EXPECT_EQ(errorOf(tri, small), "bad.obj:3: more than 2 position elements, the most this program reads");
  EXPECT_EQ(errorOf("hello, world\nthis is no mesh\n"), "bad.obj: no faces (f lines) to draw; is it a Wavefront OBJ file?");
  EXPECT_EQ(errorOf(tri), "bad.obj: no faces (f lines) to draw");
  EXPECT_EQ(errorOf("v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"),
            "bad.obj: all its positions are in one place; there is nothing to scale to the plane's size");
}

// Found by fuzz_obj: numbers a double holds but a float does not came back
// as infinities, and positions near the float limit overflowed the fit's
// extent, so the mesh held NaN.
TEST(ObjMesh, NumbersBeyondAFloatAreRefusedAndTheFitDoesNotOverflow) {
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 1e39\n"), "bad.obj:2: '1e39' is beyond a float's range (3.4e38)");
  EXPECT_EQ(errorOf("v 0 0 0\nvn 1 0 -4e38\n"), "bad.obj:2: '-4e38' is beyond a float's range (3.4e38)");
  EXPECT_EQ(errorOf("vt 0 5e38\n"), "bad.obj:1: '5e38' is beyond a float's range (3.4e38)");
  EXPECT_EQ(errorOf(std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n#\0\n", 35)),
            "bad.obj:5: holds a NUL byte; is it a Wavefront OBJ text?");
  const MeshData wide = load("v -3e38 0 0\nv 3e38 0 0\nv 0 3e38 0\nf 1 2 3\n");
  for (const auto& v : wide.vertices) {
    EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) && std::isfinite(v.position.z));
    EXPECT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z));
  }
  EXPECT_FLOAT_EQ(wide.vertices[0].position.x, -1.0f);
  EXPECT_FLOAT_EQ(wide.vertices[1].position.x, 1.0f);
  EXPECT_FLOAT_EQ(wide.vertices[2].position.y, 0.5f);
}

TEST(ObjMesh, FilesThatAreGoneBinaryOrHugeAreNamed) {
  ps::test::TempDir dir("ps_obj");
  const auto gone = ps::live::loadObjFile(dir / "gone.obj");
  ASSERT_FALSE(gone);
  EXPECT_EQ(gone.error(), (dir / "gone.obj").string() + ": there is no such file");
  {
    std::ofstream binary(dir / "binary.obj", std::ios::binary);
    binary << std::string("\x7f" "ELF\0\0\x01", 7) << "v 0 0 0\n";
  }
  const auto notText = ps::live::loadObjFile(dir / "binary.obj");
  ASSERT_FALSE(notText);
  EXPECT_NE(notText.error().find("binary.obj is not a Wavefront OBJ text"), std::string::npos) << notText.error();
  // A sparse file: its size is refused before a byte is read.
  { std::ofstream(dir / "huge.obj") << "v 0 0 0\n"; }
  std::filesystem::resize_file(dir / "huge.obj", std::uintmax_t(300) << 20);
  const auto huge = ps::live::loadObjFile(dir / "huge.obj");
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().find("huge.obj is 300 MiB; this program reads OBJ files of up to 256 MiB"), std::string::npos)
      << huge.error();
  EXPECT_FALSE(ps::live::loadObjFile(dir.path()));
}

}  // namespace
