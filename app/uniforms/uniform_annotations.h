#pragma once
// Annotations on uniform declarations: hints for the widget that edits a
// uniform, written in a `//` comment on the line that declares it, so the
// shader stays valid GLSL (shaders/README.md, "Annotations"):
//
//   uniform float shininess;        // @range(1, 256) @default(32) @log
//   uniform vec3 materialDiffuse;   // @color @default(0.1, 0.3, 0.8)
//   uniform float heightAmplitude;  // @range(0, 0.2) @group(Height field) @label(Amplitude)
//   uniform vec3 lights[4];         // @drag @step(0.01)
//   uniform float a, b;             // the annotations apply to both
//   uniform sampler2D wood;         // @texture("wood.png") @filter(nearest) @wrap(clamp) @srgb
//
// The scan also records every `uniform` declaration, annotated or not, with
// the file and line it is in, so that uniforms the compiler removed can be
// listed with where they were declared.
//
// Nothing here fails: a malformed or unknown annotation is a warning with
// the file, line and column of its '@', and the rest of the line still
// counts. Pure text processing, no GL.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/result.h"
#include "base/texture_sampling.h"
#include "shader/diagnostics.h"

namespace ps::live {

struct ExpandedSource;

struct UniformAnnotation {
  std::optional<std::pair<double, double>> range;  // @range(min, max), min < max
  // @default(...) as written: 1 value (every component; the diagonal of a
  // matrix), one element's components, or every element's. Bools are 0 or 1.
  std::vector<double> defaultValue;
  std::optional<double> step;  // @step(x), x > 0: drag speed / slider step
  bool log = false;            // @log: logarithmic slider (needs a @range with min > 0)
  bool color = false;          // @color: colour picker (vec3 and vec4)
  bool drag = false;           // @drag: unbounded drag field even with a @range
  bool hidden = false;         // @hidden: not shown
  std::string group;           // @group(text): the panel section; empty: the default one
  std::string label;           // @label(text): shown instead of the name; empty: the name
  // A sampler2D's texture slot: @texture("wood.png") names the image it
  // starts with, relative to the file that declares the uniform;
  // @filter(nearest|linear|mipmap), @wrap(repeat|clamp|mirror) and @srgb say
  // how it is sampled. Unset: mipmap, repeat, values as stored.
  std::string texture;
  std::optional<TextureFilter> filter;
  std::optional<TextureWrap> wrap;
  bool srgb = false;

  // The declaration: where the uniform is declared (its first declaration
  // when several files declare it), its type as written ("vec3", or a
  // struct's name) and array size (1 when not an array, 0 when the size is
  // not a plain number). `order` counts declarations across the scan, so
  // callers can list uniforms in source order.
  std::string file;
  int line = 0;
  std::string declaredType;
  int arraySize = 1;
  int order = 0;

  // True when the declaration carried at least one valid annotation.
  bool annotated() const;
  // @filter, @wrap and @srgb with the defaults where they are not given.
  TextureSampling sampling() const;
};

struct AnnotationScan {
  // Every uniform declared in the scanned text, by name (the base name of an
  // array), annotated or not.
  std::map<std::string, UniformAnnotation> byName;
  std::vector<Diagnostic> warnings;  // severity Warning, with file and line

  const UniformAnnotation* find(const std::string& name) const;
};

// Scans each (file name, text) pair on its own: the files of an include
// graph, or a vertex and a fragment shader. A uniform declared in several
// files keeps its first declaration; the annotations of the first annotated
// one win, and differing annotations elsewhere are a warning.
AnnotationScan scanAnnotations(const std::vector<std::pair<std::string /*file*/, std::string /*text*/>>& files);

// The same over the text a driver gets (expandIncludes' strings, joined),
// naming each line's file and line from e.lines (a /* */ comment may run
// from one string into the next, as it does for the driver). Several expanded sources
// (stages) can be merged with mergeScans. This is what a reload scans: the
// text the build already read (BuildOutcome::expanded), not the files again.
AnnotationScan scanExpandedSource(const ExpandedSource& e);

// Reads and scans each file (a ShaderSession's dependencies(): both stages
// and every include), in order. A file that cannot be read is a warning.
AnnotationScan scanFiles(const std::vector<std::filesystem::path>& files,
                         const std::function<Result<std::string>(const std::filesystem::path&)>& read);

// Adds b's uniforms and warnings to a, by the same rules as above; a
// warning a already has (the same file, line, column and text: an include
// both stages share) is not added again.
void mergeScans(AnnotationScan& a, const AnnotationScan& b);

// The annotation names, in the order the warnings list them.
const std::vector<std::string>& knownAnnotations();

// Components of a GLSL type written as text: float 1, vec3 3, mat3 9,
// mat2x3 6, bool 1, sampler2D 1 (its texture unit); 0 when not known
// (a struct). For checking @default against a declaration.
int componentsOfTypeName(std::string_view type);

// A number as annotations and `--set` write it: decimal or exponent form,
// an optional sign, "true"/"false" (1 and 0); surrounding spaces allowed.
// nullopt for anything else, and for inf and nan.
std::optional<double> parseNumber(std::string_view text);

}  // namespace ps::live
