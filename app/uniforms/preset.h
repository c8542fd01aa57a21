#pragma once
// Presets: a UniformTable's values in a JSON file, and `--set name=values`.
//
// A preset is one JSON object, uniform name -> value: a number (true/false
// for a bool) for one component, a flat array for several (a vec3 is
// [r, g, b], a vec3[4] 12 numbers, a mat3 9 numbers column after column;
// nested arrays, one per element, are read too):
//
//   { "materialDiffuse": [0.1, 0.3, 0.8], "shininess": 32, "useNormalMap": true }
//
// A sampler2D's texture slot is an object with the image file (relative to
// the preset's folder) and its content hash when it was saved:
//
//   { "wood": { "texture": "textures/wood.png", "hash": "fnv1a64:0123456789abcdef" } }
//
// The app keeps one next to the fragment shader: presetPathFor("phong.frag")
// is "phong.frag.preset.json".
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/result.h"
#include "uniforms/uniform_table.h"

namespace ps::live {

// Every value the user can set (not the app-fed ones), active or not, in the
// table's order, as the JSON object text a preset file holds (without the
// file's final newline). An image's scene record carries the same text.
// textures: the slots that show an image, written in their uniform's place
// with the file as given; a slot without one is left out.
struct TextureChoice {
  std::string uniform;
  std::filesystem::path file;
  std::string hash;  // watch/content_hash.h's contentHashText; empty: not known
};
std::string presetJson(const UniformTable& table, const std::vector<TextureChoice>& textures = {});

// Writes presetJson(table, textures) to the file, each texture's path
// relative to the preset's folder. Atomic: a temporary file in the same
// directory renamed over the old one, so a reader never sees half a preset.
Status savePreset(const std::filesystem::path& path, const UniformTable& table,
                  const std::vector<TextureChoice>& textures = {});

struct PresetLoad {
  // False when nothing could be applied at all: the file could not be read,
  // is not JSON, or is not a JSON object. problems then holds the one reason.
  bool readable = false;
  std::vector<std::string> applied;  // names set, in the file's order
  // One message per problem, each starting with the file's path:
  //   presets/a.json:3:14: not valid JSON: syntax error while parsing object - unexpected '}'; ...
  //   presets/a.json: shinyness: no uniform named 'shinyness' in this shader; did you mean 'shininess'?
  //   presets/a.json: materialDiffuse takes 3 values, got 2
  std::vector<std::string> problems;
  // The texture slots it names, for the caller to bind (the table holds no
  // images): the file as written (loadPreset: made relative to the preset's
  // folder) and the hash it had when saved.
  std::vector<TextureChoice> textures;
  bool ok() const { return readable && problems.empty(); }
};

// Sets each value the text names through UniformTable::set; a name the
// shader lacks or a value of the wrong size is reported and skipped, and the
// other values still apply. Uniforms the text does not name keep their
// values. `where` (a path, "scene record in x.png") starts every message.
PresetLoad applyPresetJson(std::string_view text, std::string_view where, UniformTable& table);

// applyPresetJson on the file's text, with the path as `where`; an
// unreadable file is one problem.
PresetLoad loadPreset(const std::filesystem::path& path, UniformTable& table);

// "<fragmentShader>.preset.json", in the shader's directory.
std::filesystem::path presetPathFor(const std::filesystem::path& fragmentShader);

// `--set name=value[,value...]`: "shininess=64", "materialDiffuse=0.2,0.4,1",
// "lights[1]=0,1,0", "useNormalMap=true". Values are numbers or
// true/false (1/0); spaces around them are allowed. The result goes to
// UniformTable::set, which checks the name and the count.
Result<std::pair<std::string, std::vector<double>>> parseSetArgument(std::string_view argument);

// The uniform name of a --set argument (before '=', trimmed); empty when
// there is no '='. Whether the rest is numbers or a file depends on the
// uniform's type, so the caller asks the table first.
std::string setArgumentName(std::string_view argument);

// `--set NAME=FILE` for a sampler2D: the name and the file as written.
// Fails in words on a missing '=', name or file.
Result<std::pair<std::string, std::filesystem::path>> parseTextureSetArgument(std::string_view argument);

}  // namespace ps::live
