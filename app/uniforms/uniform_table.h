#pragma once
// The values the user edits for a shader's uniforms, kept across recompiles.
//
// After every successful link, with the text the build compiled:
//   table.update(reflectUniforms(program), scan);  // scanExpandedSource of each stage, merged
// and every frame, as render::drawFrame's user-uniform hook (the program
// bound; the contract's Program rows are the renderer's, the rest ours):
//   render::drawFrame(in, target, [&](const gl::Program& p) { table.apply(p); });
//
// A value survives a recompile when a uniform of the same name and type is
// still there (declared, active or not); a uniform whose type changed starts
// again from its default, and its `note` says so. A value the user never
// changed follows its default, so editing @default in the source shows at
// once. A uniform that disappears from the source is remembered for the
// session and comes back with its value when it reappears with the same type.
//
// Defaults, first that applies: the uniform's @default; the contract's
// material, light and height-field values (appDefaultValues(), from
// render::defaultSceneParams());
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
#include "uniforms/uniform_entry.h"
#include "uniforms/uniform_groups.h"
#include "uniforms/uniform_reflection.h"

namespace ps::live {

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

  // Sets every active uniform that is not app-fed to its value (through
  // gl::Program's typed setters; array elements through "name[i]"). The
  // program must be bound (use()).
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

}  // namespace ps::live
