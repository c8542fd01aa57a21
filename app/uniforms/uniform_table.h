#pragma once
// The values the user edits for a shader's uniforms, kept across recompiles.
//
// After every successful link:
//   table.update(reflectUniforms(program), scanAnnotations(files));
// and every frame, after render::applyUniforms (so the user's values win over
// the SceneParams the app fed):
//   program.use(); render::applyUniforms(...); table.apply(program);
//
// A value survives a recompile when a uniform of the same name and type is
// still there (declared, active or not); a uniform whose type changed starts
// again from its default, and its `note` says so. A value the user never
// changed follows its default, so editing @default in the source shows at
// once. A uniform that disappears from the source is remembered for the
// session and comes back with its value when it reappears with the same type.
//
// Defaults, first that applies: the uniform's @default; the app's material
// and light defaults (appDefaultValues(), from render::defaultSceneParams());
// a sampler's texture unit as the program has it; zero (the identity for a
// matrix).
//
// Entries are in display order: by group (Material, Light, Height field,
// Time, then @group names in source order, then Other, then "Set by the
// app"), and within a group the contract's order (ambient, diffuse,
// specular, shininess; position then colours) and then source order.
//
// No ImGui here: a panel reads entries() and writes with set().
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "base/result.h"
#include "gl/gl.h"
#include "gl/program.h"
#include "uniforms/uniform_annotations.h"
#include "uniforms/uniform_reflection.h"

namespace ps::live {

using AppDefaults = std::map<std::string, std::vector<double>>;

// The app's own values for the contract's material, light and height-field
// uniforms (materialAmbient, materialDiffuse, materialSpecular, shininess,
// lightPosition, lightAmbient, lightDiffuse, lightSpecular, heightAmplitude,
// heightFrequency), from render::defaultSceneParams(). Floats become the
// shortest decimal that reads back as the same float (0.1f is 0.1).
AppDefaults appDefaultValues();

// Uniforms the app sets itself every frame (shaders/README.md): the
// matrices, cameraPosition, resolution, mouse, frame, time and the texture
// samplers normalMap and lightProbe. The table shows them read-only and
// never sets them.
bool isAppFed(std::string_view name);
const std::vector<std::string>& appFedNames();

// Group names the table uses besides @group ones.
inline constexpr const char* kGroupMaterial = "Material";
inline constexpr const char* kGroupLight = "Light";
inline constexpr const char* kGroupHeightField = "Height field";
inline constexpr const char* kGroupTime = "Time";
inline constexpr const char* kGroupOther = "Other";
inline constexpr const char* kGroupApp = "Set by the app";

enum class WidgetKind {
  Color,      // float vec3/vec4 with @color, or named *colour*/*color*/*ambient*/*diffuse*/*specular*
  Slider,     // @range(min, max)
  LogSlider,  // @range with @log (min > 0)
  Drag,       // no @range, @drag, matrices, ints without a range
  Checkbox,   // bool and bvecN: one box per component
  ReadOnly,   // set by the app
  Sampler,    // shows the texture unit
  Hidden,     // @hidden: not shown (still applied)
};
const char* widgetKindName(WidgetKind kind);

enum class DefaultSource { Annotation, App, Program, Zero };

struct UniformEntry {
  std::string name;          // base name of an array
  GLenum type = 0;           // 0 for an inactive uniform of a type GL does not list (a struct)
  std::string typeName;      // "vec3"; a struct's name as declared
  int arraySize = 1;         // elements (1 when not an array)
  bool isArray = false;
  int components = 0;        // per element: vec3 3, mat3 9, sampler 1; 0 for a struct
  ScalarKind kind = ScalarKind::Float;

  // components * arraySize numbers, element after element; matrices column
  // after column. Bools are 0 or 1, ints and uints whole numbers, a sampler
  // its texture unit.
  std::vector<double> value;
  std::vector<double> defaultValue;
  DefaultSource defaultSource = DefaultSource::Zero;

  // The hints and the declaration (file, line) from the scan; all empty when
  // the scanned text did not declare it.
  UniformAnnotation annotation;
  bool declared = false;
  std::string group;
  std::string label;         // @label, else the name
  WidgetKind widget = WidgetKind::Drag;
  bool appFed = false;
  // False for a uniform declared in the source that the compiled program
  // does not have; inactiveReason then says where and why.
  bool active = true;
  std::string inactiveReason;
  // What the latest update did to this value when it was not simply kept:
  // "type changed from float to vec3: reset to default".
  std::string note;

  bool isDefault() const { return value == defaultValue; }
  // The widget's bounds: @range when there is one.
  bool hasRange() const { return annotation.range.has_value(); }
};

class UniformTable {
 public:
  // Rebuilds the entries from a freshly linked program's uniforms and the
  // scan of the text it was built from, carrying values over (see above).
  void update(const std::vector<ReflectedUniform>& reflected, const AnnotationScan& scan,
              const AppDefaults& appDefaults = appDefaultValues());

  const std::vector<UniformEntry>& entries() const { return entries_; }
  // Groups with at least one entry, in display order.
  std::vector<std::string> groups() const;
  const UniformEntry* find(std::string_view name) const;

  // Sets a uniform's value: "name" takes every component of every element
  // (materialDiffuse takes 3 values, lights (vec3[4]) 12), "name[i]" one
  // element's components. Ints must be whole numbers, uints not negative,
  // bools 0 or 1. Errors, in words for --set and presets:
  //   materialDiffuse takes 3 values, got 2
  //   no uniform named 'shinyness' in this shader; did you mean 'shininess'?
  //   time is set by the app every frame and cannot be set here
  Status set(std::string_view name, const std::vector<double>& values);
  Status resetToDefault(std::string_view name);
  void resetAllToDefaults();

  // Sets every active uniform that is not app-fed to its value (glUniform*;
  // array elements through "name[i]"). The program must be bound (use()).
  void apply(const gl::Program& program) const;

  // Grows with every change of any value (set, reset, update): a renderer
  // that draws only on change compares it with the last one it drew.
  std::uint64_t revision() const { return revision_; }

 private:
  UniformEntry* findMutable(std::string_view name);

  struct Remembered {
    std::string typeName;
    int arraySize = 1;
    std::vector<double> value;
    std::vector<double> defaultValue;
    bool active = false;
  };
  std::vector<UniformEntry> entries_;
  std::map<std::string, Remembered, std::less<>> remembered_;
  std::uint64_t revision_ = 0;
};

// "float", "vec3", "vec3[4]": an entry's type as a person writes it.
std::string describeType(const UniformEntry& entry);

}  // namespace ps::live
