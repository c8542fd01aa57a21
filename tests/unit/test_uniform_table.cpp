// UniformTable (live/uniform_table.h) without GL: the reflected uniforms are
// written by hand, as reflectUniforms would return them. Values surviving
// updates, defaults, groups, widget kinds and set().
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "uniforms/uniform_table.h"

namespace {

using namespace ps::live;

ReflectedUniform U(const std::string& name, GLenum type, int arraySize = 1) {
  ReflectedUniform u;
  u.name = name;
  u.type = type;
  u.arraySize = arraySize;
  u.isArray = arraySize > 1;
  u.location = 0;
  if (isSampler(type)) u.textureUnits.assign(std::size_t(arraySize), 0);
  return u;
}

AnnotationScan scanOf(const std::string& text) { return scanAnnotations({{"t.frag", text}}); }

std::vector<std::string> names(const UniformTable& t) {
  std::vector<std::string> out;
  for (const auto& e : t.entries()) out.push_back(e.name);
  return out;
}

const UniformEntry& entry(const UniformTable& t, const std::string& name) {
  const auto* e = t.find(name);
  if (!e) {
    ADD_FAILURE() << name << " is not in the table";
    static const UniformEntry none;
    return none;
  }
  return *e;
}

TEST(UniformTable, ValuesSurviveAnUpdateWithTheSameNameAndType) {
  UniformTable t;
  const std::vector<ReflectedUniform> r = {U("gain", GL_FLOAT), U("tint", GL_FLOAT_VEC3), U("count", GL_INT)};
  t.update(r, {});
  ASSERT_TRUE(t.set("gain", {2.5}));
  ASSERT_TRUE(t.set("tint", {0.1, 0.2, 0.3}));
  ASSERT_TRUE(t.set("count", {7}));
  t.update(r, {});
  EXPECT_EQ(entry(t, "gain").value, std::vector<double>{2.5});
  EXPECT_EQ(entry(t, "tint").value, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(entry(t, "count").value, std::vector<double>{7});
  EXPECT_TRUE(entry(t, "gain").note.empty());
}

TEST(UniformTable, ATypeChangeResetsToTheDefaultWithANote) {
  UniformTable t;
  t.update({U("gain", GL_FLOAT)}, {});
  ASSERT_TRUE(t.set("gain", {2.5}));
  t.update({U("gain", GL_FLOAT_VEC3)}, scanOf("uniform vec3 gain; // @default(1, 1, 0)\n"));
  EXPECT_EQ(entry(t, "gain").value, (std::vector<double>{1, 1, 0}));
  EXPECT_EQ(entry(t, "gain").note, "type changed from float to vec3: reset to default");
  // The next update with the same type keeps what it has, without a note.
  ASSERT_TRUE(t.set("gain", {0, 0, 1}));
  t.update({U("gain", GL_FLOAT_VEC3)}, {});
  EXPECT_EQ(entry(t, "gain").value, (std::vector<double>{0, 0, 1}));
  EXPECT_TRUE(entry(t, "gain").note.empty());
}

TEST(UniformTable, ArraySizeChangeKeepsTheCommonElements) {
  UniformTable t;
  t.update({U("w", GL_FLOAT, 3)}, {});
  ASSERT_TRUE(t.set("w", {1, 2, 3}));
  t.update({U("w", GL_FLOAT, 4)}, {});
  EXPECT_EQ(entry(t, "w").value, (std::vector<double>{1, 2, 3, 0}));
  EXPECT_NE(entry(t, "w").note.find("array size changed from 3 to 4"), std::string::npos);
}

TEST(UniformTable, DefaultsPriorityAnnotationThenAppThenZero) {
  UniformTable t;
  AppDefaults app = {{"shininess", {32}}, {"materialDiffuse", {0.1, 0.3, 0.8}}};
  t.update({U("shininess", GL_FLOAT), U("materialDiffuse", GL_FLOAT_VEC3), U("other", GL_FLOAT_VEC2),
            U("m", GL_FLOAT_MAT3), U("tex", GL_SAMPLER_2D)},
           scanOf("uniform float shininess; // @default(64)\n"), app);
  EXPECT_EQ(entry(t, "shininess").value, std::vector<double>{64});
  EXPECT_EQ(entry(t, "shininess").defaultSource, DefaultSource::Annotation);
  EXPECT_EQ(entry(t, "materialDiffuse").value, (std::vector<double>{0.1, 0.3, 0.8}));
  EXPECT_EQ(entry(t, "materialDiffuse").defaultSource, DefaultSource::App);
  EXPECT_EQ(entry(t, "other").value, (std::vector<double>{0, 0}));
  EXPECT_EQ(entry(t, "other").defaultSource, DefaultSource::Zero);
  EXPECT_EQ(entry(t, "m").value, (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));  // identity
  EXPECT_EQ(entry(t, "tex").defaultSource, DefaultSource::Program);
}

TEST(UniformTable, AppDefaultsComeFromTheSceneParams) {
  const auto app = appDefaultValues();
  for (const char* name : {"materialAmbient", "materialDiffuse", "materialSpecular", "shininess", "lightPosition",
                           "lightAmbient", "lightDiffuse", "lightSpecular", "heightAmplitude", "heightFrequency"}) {
    EXPECT_TRUE(app.count(name)) << name;
  }
  EXPECT_EQ(app.at("materialDiffuse"), (std::vector<double>{0.1, 0.3, 0.8}));  // shortest float text, not 0.1000000015
  EXPECT_EQ(app.at("shininess"), std::vector<double>{32});
  EXPECT_EQ(app.at("heightAmplitude"), std::vector<double>{0.05});
  UniformTable t;
  t.update({U("lightPosition", GL_FLOAT_VEC3)}, {});  // the default argument is appDefaultValues()
  EXPECT_EQ(entry(t, "lightPosition").value, app.at("lightPosition"));
}

TEST(UniformTable, DefaultSpreadsOverComponentsAndElements) {
  UniformTable t;
  t.update({U("a", GL_FLOAT_VEC3), U("b", GL_FLOAT_VEC2, 3), U("m", GL_FLOAT_MAT2), U("flags", GL_BOOL_VEC2),
            U("n", GL_INT)},
           scanOf("uniform vec3 a; // @default(0.5)\n"
                  "uniform vec2 b[3]; // @default(1, 2)\n"
                  "uniform mat2 m; // @default(2)\n"
                  "uniform bvec2 flags; // @default(true, false)\n"
                  "uniform int n; // @default(2.6)\n"));
  EXPECT_EQ(entry(t, "a").value, (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_EQ(entry(t, "b").value, (std::vector<double>{1, 2, 1, 2, 1, 2}));
  EXPECT_EQ(entry(t, "m").value, (std::vector<double>{2, 0, 0, 2}));
  EXPECT_EQ(entry(t, "flags").value, (std::vector<double>{1, 0}));
  EXPECT_EQ(entry(t, "n").value, std::vector<double>{3});
}

TEST(UniformTable, AnUntouchedValueFollowsAnEditedDefault) {
  UniformTable t;
  const std::vector<ReflectedUniform> r = {U("a", GL_FLOAT), U("b", GL_FLOAT)};
  t.update(r, scanOf("uniform float a; // @default(1)\nuniform float b; // @default(1)\n"));
  ASSERT_TRUE(t.set("b", {5}));
  t.update(r, scanOf("uniform float a; // @default(2)\nuniform float b; // @default(2)\n"));
  EXPECT_EQ(entry(t, "a").value, std::vector<double>{2});  // never touched: follows
  EXPECT_EQ(entry(t, "b").value, std::vector<double>{5});  // the user's value stays
}

TEST(UniformTable, ResetToDefault) {
  UniformTable t;
  t.update({U("a", GL_FLOAT), U("b", GL_FLOAT_VEC2)}, scanOf("uniform float a; // @default(3)\n"));
  ASSERT_TRUE(t.set("a", {9}));
  ASSERT_TRUE(t.set("b", {9, 9}));
  EXPECT_FALSE(entry(t, "a").isDefault());
  ASSERT_TRUE(t.resetToDefault("a"));
  EXPECT_EQ(entry(t, "a").value, std::vector<double>{3});
  EXPECT_TRUE(entry(t, "a").isDefault());
  EXPECT_FALSE(entry(t, "b").isDefault());
  t.resetAllToDefaults();
  EXPECT_TRUE(entry(t, "b").isDefault());
  EXPECT_FALSE(t.resetToDefault("nope"));
}

TEST(UniformTable, AValueComesBackWhenItsUniformReturns) {
  UniformTable t;
  t.update({U("a", GL_FLOAT), U("b", GL_FLOAT)}, {});
  ASSERT_TRUE(t.set("a", {4}));
  t.update({U("b", GL_FLOAT)}, {});
  EXPECT_EQ(t.find("a"), nullptr);
  t.update({U("a", GL_FLOAT), U("b", GL_FLOAT)}, {});
  EXPECT_EQ(entry(t, "a").value, std::vector<double>{4});
}

TEST(UniformTable, DeclaredButInactiveUniformsAreListedWithTheReason) {
  UniformTable t;
  auto scan = scanAnnotations({{"phong.frag", "#version 330 core\nuniform float used;\nuniform vec3 unused; // @color\n"
                                              "struct L { vec3 p; };\nuniform L light;\n"}});
  t.update({U("used", GL_FLOAT), U("light.p", GL_FLOAT_VEC3)}, scan);
  const auto& e = entry(t, "unused");
  EXPECT_FALSE(e.active);
  EXPECT_EQ(e.inactiveReason, "declared in phong.frag:3 but not used by the compiled program, so the driver removed it");
  EXPECT_EQ(e.typeName, "vec3");
  EXPECT_EQ(e.type, GLenum(GL_FLOAT_VEC3));
  EXPECT_EQ(e.widget, WidgetKind::Color);
  EXPECT_TRUE(entry(t, "used").active);
  EXPECT_EQ(t.find("light"), nullptr);  // its member is active
  EXPECT_TRUE(entry(t, "light.p").active);
  // An inactive uniform keeps a value set while it was inactive.
  ASSERT_TRUE(t.set("unused", {1, 0, 0}));
  t.update({U("used", GL_FLOAT), U("unused", GL_FLOAT_VEC3)}, scan);
  EXPECT_TRUE(entry(t, "unused").active);
  EXPECT_EQ(entry(t, "unused").value, (std::vector<double>{1, 0, 0}));
}

TEST(UniformTable, AnInactiveUniformBecomingActiveKeepsItsValueWhateverTheSpelling) {
  UniformTable t;
  const auto scan = scanOf("uniform mat2x2 m;\n");
  t.update({}, scan);
  EXPECT_EQ(entry(t, "m").typeName, "mat2");
  ASSERT_TRUE(t.set("m", {1, 2, 3, 4}));
  t.update({U("m", GL_FLOAT_MAT2)}, scan);
  EXPECT_TRUE(entry(t, "m").active);
  EXPECT_EQ(entry(t, "m").value, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_TRUE(entry(t, "m").note.empty()) << entry(t, "m").note;
}

TEST(UniformTable, GroupsInTheirOrder) {
  UniformTable t;
  // Reflected in an order unlike the display order.
  t.update({U("zeta", GL_FLOAT), U("time", GL_FLOAT), U("heightFrequency", GL_FLOAT), U("lightSpecular", GL_FLOAT_VEC3),
            U("shininess", GL_FLOAT), U("mvp", GL_FLOAT_MAT4), U("custom", GL_FLOAT), U("heightAmplitude", GL_FLOAT),
            U("materialAmbient", GL_FLOAT_VEC3), U("lightPosition", GL_FLOAT_VEC3), U("alpha", GL_FLOAT),
            U("materialSpecular", GL_FLOAT_VEC3), U("materialDiffuse", GL_FLOAT_VEC3), U("moved", GL_FLOAT)},
           scanOf("uniform float zeta;\nuniform float custom; // @group(Waves)\nuniform float alpha;\n"
                  "uniform float moved; // @group(Material)\n"));
  EXPECT_EQ(t.groups(), (std::vector<std::string>{"Material", "Light", "Height field", "Time", "Waves", "Other",
                                                   "Set by the app"}));
  EXPECT_EQ(names(t), (std::vector<std::string>{"materialAmbient", "materialDiffuse", "materialSpecular", "shininess",
                                                "moved", "lightPosition", "lightSpecular", "heightAmplitude",
                                                "heightFrequency", "time", "custom", "zeta", "alpha", "mvp"}));
  EXPECT_EQ(entry(t, "custom").group, "Waves");
  EXPECT_EQ(entry(t, "moved").group, "Material");
}

TEST(UniformTable, GroupAnnotationOverridesTheContractsGroup) {
  UniformTable t;
  t.update({U("shininess", GL_FLOAT)}, scanOf("uniform float shininess; // @group(Looks) @label(Shine)\n"));
  EXPECT_EQ(entry(t, "shininess").group, "Looks");
  EXPECT_EQ(entry(t, "shininess").label, "Shine");
}

TEST(UniformTable, WidgetKinds) {
  UniformTable t;
  t.update({U("materialDiffuse", GL_FLOAT_VEC3), U("rimColour", GL_FLOAT_VEC4), U("skyCOLOR", GL_FLOAT_VEC3),
            U("ambientTerm", GL_FLOAT_VEC3), U("tint", GL_FLOAT_VEC3), U("direction", GL_FLOAT_VEC3),
            U("diffuseCount", GL_INT), U("shininess", GL_FLOAT), U("gain", GL_FLOAT), U("wide", GL_FLOAT),
            U("free", GL_FLOAT), U("enabled", GL_BOOL), U("mask", GL_BOOL_VEC3), U("mvp", GL_FLOAT_MAT4),
            U("time", GL_FLOAT), U("tex", GL_SAMPLER_2D), U("cube", GL_SAMPLER_CUBE), U("secret", GL_FLOAT),
            U("lightDiffuse", GL_FLOAT_VEC3), U("m", GL_FLOAT_MAT3), U("normalMap", GL_SAMPLER_2D)},
           scanOf("uniform vec3 tint; // @color\n"
                  "uniform float shininess; // @range(1, 256) @log\n"
                  "uniform float gain; // @range(0, 2)\n"
                  "uniform float wide; // @range(0, 2) @drag\n"
                  "uniform float secret; // @hidden\n"));
  auto kind = [&](const char* n) { return widgetKindName(entry(t, n).widget); };
  EXPECT_STREQ(kind("materialDiffuse"), "color");
  EXPECT_STREQ(kind("rimColour"), "color");
  EXPECT_STREQ(kind("skyCOLOR"), "color");
  EXPECT_STREQ(kind("ambientTerm"), "color");
  EXPECT_STREQ(kind("lightDiffuse"), "color");
  EXPECT_STREQ(kind("tint"), "color");
  EXPECT_STREQ(kind("direction"), "drag");
  EXPECT_STREQ(kind("diffuseCount"), "drag");  // an int, not a colour
  EXPECT_STREQ(kind("shininess"), "log slider");
  EXPECT_STREQ(kind("gain"), "slider");
  EXPECT_STREQ(kind("wide"), "drag");
  EXPECT_STREQ(kind("free"), "drag");
  EXPECT_STREQ(kind("enabled"), "checkbox");
  EXPECT_STREQ(kind("mask"), "checkbox");
  EXPECT_STREQ(kind("mvp"), "read-only");
  EXPECT_STREQ(kind("time"), "read-only");
  EXPECT_STREQ(kind("normalMap"), "read-only");
  EXPECT_STREQ(kind("tex"), "texture");  // a user's sampler2D is a texture slot
  EXPECT_STREQ(kind("cube"), "sampler");
  EXPECT_STREQ(kind("secret"), "hidden");
  EXPECT_STREQ(kind("m"), "drag");
  EXPECT_TRUE(entry(t, "mvp").appFed);
  EXPECT_FALSE(entry(t, "m").appFed);
}

TEST(UniformTable, AppFedNames) {
  for (const char* n : {"modelMatrix", "viewMatrix", "projectionMatrix", "modelViewMatrix", "normalMatrix", "mvp",
                        "cameraPosition", "resolution", "mouse", "frame", "time"}) {
    EXPECT_TRUE(isAppFed(n)) << n;
  }
  EXPECT_FALSE(isAppFed("materialDiffuse"));
  EXPECT_FALSE(isAppFed("shininess"));
}

TEST(UniformTable, SetChecksTheArity) {
  UniformTable t;
  t.update({U("materialDiffuse", GL_FLOAT_VEC3), U("lights", GL_FLOAT_VEC3, 4), U("shininess", GL_FLOAT)}, {});
  auto s = t.set("materialDiffuse", {1, 2});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "materialDiffuse takes 3 values, got 2");
  s = t.set("shininess", {1, 2});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "shininess takes 1 value, got 2");
  s = t.set("lights", {1, 0, 0});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "lights takes 12 values (4 x vec3), got 3; to set one element write lights[i]");
  ASSERT_TRUE(t.set("lights[2]", {1, 0, 0}));
  EXPECT_EQ(entry(t, "lights").value, (std::vector<double>{0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}));
  s = t.set("lights[4]", {1, 0, 0});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "lights[4] is out of range: lights has 4 elements (0..3)");
  s = t.set("shininess[0]", {1});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "shininess is a float, not an array");
  ASSERT_TRUE(t.set("lights", std::vector<double>(12, 0.5)));
}

TEST(UniformTable, SetRejectsUnknownNamesAndSuggestsCloseOnes) {
  UniformTable t;
  t.update({U("shininess", GL_FLOAT)}, {});
  auto s = t.set("shinyness", {1});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "no uniform named 'shinyness' in this shader; did you mean 'shininess'?");
  s = t.set("completelyDifferent", {1});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "no uniform named 'completelyDifferent' in this shader");
}

TEST(UniformTable, SetChecksTheKind) {
  UniformTable t;
  t.update({U("n", GL_INT), U("u", GL_UNSIGNED_INT), U("b", GL_BOOL), U("tex", GL_SAMPLER_CUBE), U("time", GL_FLOAT)},
           {});
  EXPECT_EQ(t.set("n", {1.5}).error(), "n (int) takes whole numbers, got 1.5");
  EXPECT_EQ(t.set("u", {-1}).error(), "u (uint) takes whole numbers >= 0, got -1");
  EXPECT_EQ(t.set("b", {2}).error(), "b (bool) takes true/false (1/0), got 2");
  EXPECT_EQ(t.set("tex", {-1}).error(), "tex (samplerCube) takes a texture unit >= 0, got -1");
  EXPECT_EQ(t.set("time", {1}).error(), "time is set by the app every frame and cannot be set here");
  EXPECT_TRUE(t.set("n", {-3}));
  EXPECT_TRUE(t.set("u", {3}));
  EXPECT_TRUE(t.set("b", {1}));
  EXPECT_TRUE(t.set("tex", {3}));
}

TEST(UniformTable, RevisionGrowsWithEveryChange) {
  UniformTable t;
  const auto r0 = t.revision();
  t.update({U("a", GL_FLOAT)}, {});
  const auto r1 = t.revision();
  EXPECT_GT(r1, r0);
  ASSERT_TRUE(t.set("a", {1}));
  EXPECT_GT(t.revision(), r1);
  const auto r2 = t.revision();
  EXPECT_FALSE(t.set("a", {1, 2}));
  EXPECT_EQ(t.revision(), r2);
}

TEST(UniformTable, DescribeType) {
  UniformTable t;
  t.update({U("a", GL_FLOAT_VEC3, 4), U("b", GL_FLOAT_MAT2x3)}, {});
  EXPECT_EQ(describeType(entry(t, "a")), "vec3[4]");
  EXPECT_EQ(describeType(entry(t, "b")), "mat2x3");
  EXPECT_EQ(entry(t, "b").components, 6);
}

TEST(UniformReflectionHelpers, TypeHelpers) {
  EXPECT_EQ(componentCount(GL_FLOAT), 1);
  EXPECT_EQ(componentCount(GL_FLOAT_VEC3), 3);
  EXPECT_EQ(componentCount(GL_INT_VEC2), 2);
  EXPECT_EQ(componentCount(GL_UNSIGNED_INT_VEC4), 4);
  EXPECT_EQ(componentCount(GL_BOOL_VEC3), 3);
  EXPECT_EQ(componentCount(GL_FLOAT_MAT4), 16);
  EXPECT_EQ(componentCount(GL_FLOAT_MAT3x2), 6);
  EXPECT_EQ(componentCount(GL_SAMPLER_CUBE), 1);
  EXPECT_EQ(componentCount(0x1234), 0);
  EXPECT_EQ(scalarKind(GL_UNSIGNED_INT), ScalarKind::Uint);
  EXPECT_EQ(scalarKind(GL_BOOL_VEC2), ScalarKind::Bool);
  EXPECT_EQ(scalarKind(GL_INT_VEC3), ScalarKind::Int);
  EXPECT_EQ(scalarKind(GL_FLOAT_MAT2), ScalarKind::Float);
  EXPECT_TRUE(isMatrix(GL_FLOAT_MAT2));
  EXPECT_FALSE(isMatrix(GL_FLOAT_VEC4));
  EXPECT_EQ(matrixColumns(GL_FLOAT_MAT2x3), 2);
  EXPECT_EQ(matrixRows(GL_FLOAT_MAT2x3), 3);
  EXPECT_TRUE(isSampler(GL_SAMPLER_2D));
  EXPECT_FALSE(isSampler(GL_INT));
  EXPECT_STREQ(typeName(GL_FLOAT_VEC3), "vec3");
  EXPECT_STREQ(typeName(GL_SAMPLER_CUBE), "samplerCube");
  EXPECT_STREQ(typeName(0x1234), "unknown");
  EXPECT_EQ(typeFromName("mat4"), GLenum(GL_FLOAT_MAT4));
  EXPECT_EQ(typeFromName("mat3x3"), GLenum(GL_FLOAT_MAT3));
  EXPECT_EQ(typeFromName("Light"), std::nullopt);
}

}  // namespace

// Without @default, a ranged uniform starts at the end of its range nearest
// to zero, so its slider never opens outside the range.
TEST(UniformTableDefaults, RangedUniformWithoutDefaultStartsInsideItsRange) {
  ps::live::AnnotationScan scan = ps::live::scanAnnotations({{"t.frag", "uniform int steps; // @range(1, 16)\n"}});
  ps::live::UniformTable table;
  table.update({{"steps", GL_INT, 1, false, 0, {}}}, scan, {});
  const auto* e = table.find("steps");
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->defaultValue.size(), 1u);
  EXPECT_EQ(e->defaultValue[0], 1.0);
  EXPECT_EQ(e->value[0], 1.0);
}
