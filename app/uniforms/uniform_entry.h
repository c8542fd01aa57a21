#pragma once
// One row of the uniform table: a uniform's type, its value and default,
// its annotations and where the panel shows it, and which widget edits it.
#include <string>
#include <vector>

#include "gl/gl.h"
#include "uniforms/uniform_annotations.h"
#include "uniforms/uniform_reflection.h"

namespace ps::live {

enum class WidgetKind {
  Color,      // float vec3/vec4 with @color, or named *colour*/*color*/*ambient*/*diffuse*/*specular*
  Slider,     // @range(min, max)
  LogSlider,  // @range with @log (min > 0)
  Drag,       // no @range, @drag, matrices, ints without a range
  Checkbox,   // bool and bvecN: one box per component
  ReadOnly,   // set by the app
  Sampler,    // shows the texture unit (a samplerCube, a sampler3D, ...)
  Texture,    // a user's sampler2D: a texture slot that takes an image file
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

// A sampler2D of the shader's own (not an array, not the app's normalMap or
// lightProbe): it has a texture slot, shown with the Texture widget unless
// @hidden, and bound either way.
bool isTextureSlot(const UniformEntry& entry);

// The widget for an entry whose type, annotation and appFed are set.
WidgetKind widgetFor(const UniformEntry& entry);

// "float", "vec3", "vec3[4]": an entry's type as a person writes it.
std::string describeType(const UniformEntry& entry);

}  // namespace ps::live
