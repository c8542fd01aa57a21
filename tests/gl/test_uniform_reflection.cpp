// Uniform reflection and the uniform table against a real driver: a shader
// that reads one uniform of every type the table handles (so none is
// optimised away) and declares one it never reads. The reflected names,
// types and array sizes; the unused one listed inactive with the reason;
// values set through UniformTable::apply read back with glGetUniform*; and
// the values surviving a recompile of a changed shader.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "shader/program_builder.h"
#include "uniforms/uniform_annotations.h"
#include "uniforms/uniform_reflection.h"
#include "uniforms/uniform_table.h"

namespace {

using namespace ps;
using namespace ps::live;
using test::GlTest;

const char* const kVertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
void main() { gl_Position = vec4(position, 1.0); }
)glsl";

// Every uniform here contributes to the output, except uUnused.
const char* const kFragment = R"glsl(#version 330 core
uniform float uF;       // @range(0, 2) @default(0.5)
uniform int uI;
uniform uint uU;
uniform bool uB;
uniform vec2 uV2;
uniform vec3 uV3;       // @color
uniform vec4 uV4;
uniform ivec2 uI2;
uniform ivec3 uI3;
uniform ivec4 uI4;
uniform uvec2 uU2;
uniform uvec3 uU3;
uniform uvec4 uU4;
uniform bvec2 uB2;
uniform bvec3 uB3;
uniform bvec4 uB4;
uniform mat2 uM2;
uniform mat3 uM3;
uniform mat4 uM4;
uniform vec3 uArr[4];
uniform sampler2D uTex;
uniform samplerCube uCube;
uniform float uUnused;  // @range(0, 1)
out vec4 fragColor;
void main() {
  float s = uF + float(uI) + float(uU) + (uB ? 1.0 : 0.0);
  s += uV2.x + uV2.y + dot(uV3, vec3(1.0)) + dot(uV4, vec4(1.0));
  s += float(uI2.x + uI2.y + uI3.x + uI3.y + uI3.z + uI4.x + uI4.y + uI4.z + uI4.w);
  s += float(uU2.x + uU2.y + uU3.x + uU3.y + uU3.z + uU4.x + uU4.y + uU4.z + uU4.w);
  s += (any(uB2) ? 1.0 : 0.0) + (any(uB3) ? 2.0 : 0.0) + (all(uB4) ? 4.0 : 0.0);
  s += dot(uM2 * vec2(1.0), vec2(1.0)) + dot(uM3 * vec3(1.0), vec3(1.0)) + dot(uM4 * vec4(1.0), vec4(1.0));
  for (int i = 0; i < 4; ++i) s += dot(uArr[i], vec3(1.0));
  s += texture(uTex, vec2(0.5)).r + texture(uCube, vec3(1.0, 0.0, 0.0)).g;
  fragColor = vec4(s, 0.0, 0.0, 1.0);
}
)glsl";

struct Expected {
  GLenum type;
  int arraySize;
};

const std::map<std::string, Expected>& expectedUniforms() {
  static const std::map<std::string, Expected> m = {
      {"uF", {GL_FLOAT, 1}},         {"uI", {GL_INT, 1}},
      {"uU", {GL_UNSIGNED_INT, 1}},  {"uB", {GL_BOOL, 1}},
      {"uV2", {GL_FLOAT_VEC2, 1}},   {"uV3", {GL_FLOAT_VEC3, 1}},
      {"uV4", {GL_FLOAT_VEC4, 1}},   {"uI2", {GL_INT_VEC2, 1}},
      {"uI3", {GL_INT_VEC3, 1}},     {"uI4", {GL_INT_VEC4, 1}},
      {"uU2", {GL_UNSIGNED_INT_VEC2, 1}}, {"uU3", {GL_UNSIGNED_INT_VEC3, 1}},
      {"uU4", {GL_UNSIGNED_INT_VEC4, 1}}, {"uB2", {GL_BOOL_VEC2, 1}},
      {"uB3", {GL_BOOL_VEC3, 1}},    {"uB4", {GL_BOOL_VEC4, 1}},
      {"uM2", {GL_FLOAT_MAT2, 1}},   {"uM3", {GL_FLOAT_MAT3, 1}},
      {"uM4", {GL_FLOAT_MAT4, 1}},   {"uArr", {GL_FLOAT_VEC3, 4}},
      {"uTex", {GL_SAMPLER_2D, 1}},  {"uCube", {GL_SAMPLER_CUBE, 1}},
  };
  return m;
}

std::optional<gl::Program> build(const std::string& fragment) {
  auto outcome = buildProgramFromText(kVertex, "reflect.vert", fragment, "reflect.frag");
  if (!outcome.ok()) {
    ADD_FAILURE() << outcome.report() << outcome.rawLog;
    return std::nullopt;
  }
  return std::move(outcome.program);
}

AnnotationScan scanOf(const std::string& fragment) {
  return scanAnnotations({{"reflect.vert", kVertex}, {"reflect.frag", fragment}});
}

// Distinct values for every component of every user uniform: 1, 2, 3, ...
// (bools alternate), so a value landing in the wrong place shows.
std::map<std::string, std::vector<double>> distinctValues(const UniformTable& table) {
  std::map<std::string, std::vector<double>> out;
  int next = 1;
  for (const auto& e : table.entries()) {
    // A sampler2D's slot takes an image, and its unit is the table's choice.
    if (!e.active || e.appFed || e.widget == WidgetKind::Texture) continue;
    std::vector<double> v;
    for (std::size_t i = 0; i < e.value.size(); ++i, ++next) {
      if (e.kind == ScalarKind::Bool) {
        v.push_back(double(next % 2));
      } else if (e.widget == WidgetKind::Sampler) {
        v.push_back(double(2 + next % 5));
      } else if (e.kind == ScalarKind::Float) {
        v.push_back(next + 0.25);
      } else {
        v.push_back(double(next));
      }
    }
    out[e.name] = v;
  }
  return out;
}

// The program's current value of one entry, element by element, read back.
std::vector<double> readBack(const gl::Program& program, const UniformEntry& e) {
  std::vector<double> out;
  for (int i = 0; i < e.arraySize; ++i) {
    const std::string name = e.isArray ? e.name + "[" + std::to_string(i) + "]" : e.name;
    const GLint location = glGetUniformLocation(program.id(), name.c_str());
    EXPECT_GE(location, 0) << name;
    if (location < 0) return out;
    if (e.kind == ScalarKind::Float) {
      GLfloat f[16] = {};
      glGetUniformfv(program.id(), location, f);
      for (int k = 0; k < e.components; ++k) out.push_back(double(f[k]));
    } else if (e.kind == ScalarKind::Uint) {
      GLuint u[4] = {};
      glGetUniformuiv(program.id(), location, u);
      for (int k = 0; k < e.components; ++k) out.push_back(double(u[k]));
    } else {
      GLint n[4] = {};
      glGetUniformiv(program.id(), location, n);
      for (int k = 0; k < e.components; ++k) out.push_back(double(n[k]));
    }
  }
  return out;
}

void expectProgramHolds(const gl::Program& program, const UniformTable& table,
                        const std::map<std::string, std::vector<double>>& values) {
  for (const auto& [name, v] : values) {
    const auto* e = table.find(name);
    ASSERT_NE(e, nullptr) << name;
    const auto got = readBack(program, *e);
    ASSERT_EQ(got.size(), v.size()) << name;
    for (std::size_t i = 0; i < v.size(); ++i) EXPECT_FLOAT_EQ(float(got[i]), float(v[i])) << name << "[" << i << "]";
  }
}

class UniformReflection : public GlTest {};

TEST_F(UniformReflection, ListsEveryTypeWithItsArraySize) {
  auto program = build(kFragment);
  ASSERT_TRUE(program);
  const auto reflected = reflectUniforms(*program);
  std::map<std::string, ReflectedUniform> byName;
  for (const auto& u : reflected) byName[u.name] = u;
  for (const auto& [name, expected] : expectedUniforms()) {
    auto it = byName.find(name);
    ASSERT_NE(it, byName.end()) << name << " was not reflected";
    EXPECT_EQ(it->second.type, expected.type) << name << " is " << typeName(it->second.type);
    EXPECT_EQ(it->second.arraySize, expected.arraySize) << name;
    EXPECT_GE(it->second.location, 0) << name;
  }
  EXPECT_EQ(byName.count("uUnused"), 0u) << "the driver was expected to remove uUnused";
  EXPECT_EQ(byName.size(), expectedUniforms().size());
  EXPECT_TRUE(byName["uArr"].isArray);
  EXPECT_FALSE(byName["uV3"].isArray);
  EXPECT_STREQ(typeName(byName["uCube"].type), "samplerCube");
  EXPECT_EQ(byName["uTex"].textureUnits, std::vector<int>{0});
  EXPECT_TRUE(byName["uF"].textureUnits.empty());
}

TEST_F(UniformReflection, SamplersReportTheirCurrentUnit) {
  auto program = build(kFragment);
  ASSERT_TRUE(program);
  program->use();
  glUniform1i(program->uniformLocation("uTex"), 5);
  glUseProgram(0);
  for (const auto& u : reflectUniforms(*program)) {
    if (u.name == "uTex") {
      EXPECT_EQ(u.textureUnits, std::vector<int>{5});
    }
  }
  UniformTable table;
  program->use();
  glUniform1i(program->uniformLocation("uCube"), 5);
  glUseProgram(0);
  table.update(reflectUniforms(*program), scanOf(kFragment));
  EXPECT_EQ(table.find("uCube")->value, std::vector<double>{5});
  EXPECT_EQ(table.find("uCube")->defaultSource, DefaultSource::Program);
  EXPECT_EQ(table.find("uCube")->widget, WidgetKind::Sampler);
  // A sampler2D of the shader's own is a texture slot, on the first unit
  // after the app's, whatever the program had.
  EXPECT_EQ(table.find("uTex")->value, std::vector<double>{double(render::kFirstUserTextureUnit)});
  EXPECT_EQ(table.find("uTex")->widget, WidgetKind::Texture);
}

TEST_F(UniformReflection, TheUnusedUniformIsInactiveWithTheReason) {
  auto program = build(kFragment);
  ASSERT_TRUE(program);
  UniformTable table;
  table.update(reflectUniforms(*program), scanOf(kFragment));
  const auto* unused = table.find("uUnused");
  ASSERT_NE(unused, nullptr);
  EXPECT_FALSE(unused->active);
  EXPECT_EQ(unused->inactiveReason,
            "declared in reflect.frag:24 but not used by the compiled program, so the driver removed it");
  EXPECT_EQ(unused->widget, WidgetKind::Slider);
  for (const auto& [name, expected] : expectedUniforms()) {
    ASSERT_NE(table.find(name), nullptr) << name;
    EXPECT_TRUE(table.find(name)->active) << name;
  }
  // The annotations reached the entries.
  EXPECT_EQ(table.find("uF")->value, std::vector<double>{0.5});
  EXPECT_EQ(table.find("uF")->widget, WidgetKind::Slider);
  EXPECT_EQ(table.find("uV3")->widget, WidgetKind::Color);
  EXPECT_EQ(table.find("uB4")->widget, WidgetKind::Checkbox);
}

TEST_F(UniformReflection, ApplySetsEveryValueInTheProgram) {
  auto program = build(kFragment);
  ASSERT_TRUE(program);
  UniformTable table;
  table.update(reflectUniforms(*program), scanOf(kFragment));
  const auto values = distinctValues(table);
  ASSERT_EQ(values.size(), expectedUniforms().size() - 1);  // all but uTex, a texture slot
  for (const auto& [name, v] : values) ASSERT_TRUE(table.set(name, v)) << name;
  program->use();
  table.apply(*program);
  glUseProgram(0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  expectProgramHolds(*program, table, values);
  expectProgramHolds(*program, table, {{"uTex", {double(render::kFirstUserTextureUnit)}}});
}

TEST_F(UniformReflection, DefaultsReachTheProgram) {
  auto program = build(kFragment);
  ASSERT_TRUE(program);
  UniformTable table;
  table.update(reflectUniforms(*program), scanOf(kFragment));
  program->use();
  table.apply(*program);
  glUseProgram(0);
  GLfloat f = 0;
  glGetUniformfv(program->id(), program->uniformLocation("uF"), &f);
  EXPECT_FLOAT_EQ(f, 0.5f);
  GLfloat m[9] = {};
  glGetUniformfv(program->id(), program->uniformLocation("uM3"), m);
  EXPECT_FLOAT_EQ(m[0], 1.0f);  // identity
  EXPECT_FLOAT_EQ(m[1], 0.0f);
  EXPECT_FLOAT_EQ(m[4], 1.0f);
}

TEST_F(UniformReflection, ValuesPersistAcrossARecompileOfAChangedShader) {
  auto first = build(kFragment);
  ASSERT_TRUE(first);
  UniformTable table;
  table.update(reflectUniforms(*first), scanOf(kFragment));
  auto values = distinctValues(table);
  for (const auto& [name, v] : values) ASSERT_TRUE(table.set(name, v)) << name;

  // The edit: uV2 becomes a vec3, uUnused is now read, a new uniform appears,
  // and lines move (a comment at the top).
  std::string changed = kFragment;
  changed.replace(changed.find("uniform vec2 uV2;"), 17, "uniform vec3 uV2;");
  changed.replace(changed.find("uV2.x + uV2.y"), 13, "uV2.x + uV2.z");
  changed.replace(changed.find("fragColor = vec4(s"), 18, "fragColor = vec4(s + uUnused + uNew");
  changed.replace(changed.find("out vec4 fragColor;"), 19, "uniform float uNew; // @default(7)\nout vec4 fragColor;");
  changed.insert(changed.find('\n') + 1, "// edited\n");
  auto second = build(changed);
  ASSERT_TRUE(second);
  table.update(reflectUniforms(*second), scanOf(changed));

  const auto* v2 = table.find("uV2");
  ASSERT_NE(v2, nullptr);
  EXPECT_EQ(v2->typeName, "vec3");
  EXPECT_EQ(v2->value, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(v2->note, "type changed from vec2 to vec3: reset to default");
  values.erase("uV2");
  EXPECT_TRUE(table.find("uUnused")->active);
  EXPECT_EQ(table.find("uNew")->value, std::vector<double>{7});

  second->use();
  table.apply(*second);
  glUseProgram(0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  expectProgramHolds(*second, table, values);
  GLfloat v[3] = {9, 9, 9};
  glGetUniformfv(second->id(), second->uniformLocation("uV2"), v);
  EXPECT_FLOAT_EQ(v[0], 0.0f);
  GLfloat n = 0;
  glGetUniformfv(second->id(), second->uniformLocation("uNew"), &n);
  EXPECT_FLOAT_EQ(n, 7.0f);
}

TEST_F(UniformReflection, TheShippedShadersContractUniformsAreAppFed) {
  auto program = test::buildShippedProgram("default.vert", "phong.frag");
  ASSERT_TRUE(program);
  const auto vert = test::readFileText(test::sourcePath("shaders/default.vert"));
  const auto frag = test::readFileText(test::sourcePath("shaders/phong.frag"));
  UniformTable table;
  table.update(reflectUniforms(*program), scanAnnotations({{"default.vert", vert}, {"phong.frag", frag}}));
  for (const auto& e : table.entries()) {
    SCOPED_TRACE(e.name);
    if (e.name == "materialDiffuse") {
      EXPECT_FALSE(e.appFed);
      EXPECT_EQ(e.group, kGroupMaterial);
      EXPECT_EQ(e.widget, WidgetKind::Color);
      EXPECT_EQ(e.value, appDefaultValues().at("materialDiffuse"));
    }
    if (e.name == "mvp" || e.name == "normalMap") {
      EXPECT_TRUE(e.appFed);
      EXPECT_EQ(e.widget, WidgetKind::ReadOnly);
    }
  }
  ASSERT_NE(table.find("materialDiffuse"), nullptr);
  // apply leaves the app-fed ones alone: the sampler units the app set stay.
  program->use();
  glUniform1i(program->uniformLocation("normalMap"), 0);
  table.apply(*program);
  GLint unit = -1;
  glGetUniformiv(program->id(), program->uniformLocation("normalMap"), &unit);
  EXPECT_EQ(unit, 0);
  glUseProgram(0);
}

}  // namespace
