#include "uniforms/preset.h"

#include <cmath>
#include <limits>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "uniforms/preset_textures.h"
#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::live {

namespace {

using json = nlohmann::ordered_json;
using ordered_json = nlohmann::ordered_json;

// The shortest decimal that reads back as the same float, so that a preset
// says 0.1 and not 0.10000000149011612.
double asFloatText(double v) {
  const float f = float(v);
  char buffer[32];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(f));
    if (std::strtof(buffer, nullptr) == f) break;
  }
  return std::strtod(buffer, nullptr);
}

ordered_json component(double v, ScalarKind kind, bool sampler) {
  if (sampler) return std::int64_t(v);
  switch (kind) {
    case ScalarKind::Float: return asFloatText(v);
    case ScalarKind::Int: return std::int64_t(v);
    case ScalarKind::Uint: return std::uint64_t(v);
    case ScalarKind::Bool: return v != 0.0;
  }
  return v;
}

const char* jsonTypeName(const json& j) {
  return j.type_name();
}

// A preset value as numbers; an error message (without the path) otherwise.
Result<std::vector<double>> numbersOf(const std::string& name, const json& j) {
  auto scalar = [](const json& v, std::vector<double>& out) {
    if (v.is_boolean()) {
      out.push_back(v.get<bool>() ? 1.0 : 0.0);
      return true;
    }
    if (v.is_number()) {
      out.push_back(v.get<double>());
      return true;
    }
    return false;
  };
  std::vector<double> out;
  const std::string expected = name + ": expected a number, true/false or an array of them, got ";
  // A uniform is a float or an int: a number beyond float's range (1e999
  // reads as infinity) would turn into inf or NaN on the GPU.
  const auto inRange = [&](std::vector<double> values) -> Result<std::vector<double>> {
    for (double v : values)
      if (!std::isfinite(v) || std::abs(v) > double(std::numeric_limits<float>::max()))
        return fail(name + ": " + std::to_string(v) + " is not a finite number a float can hold");
    return values;
  };
  if (scalar(j, out)) return inRange(std::move(out));
  if (!j.is_array()) return fail(expected + jsonTypeName(j));
  for (const auto& element : j) {
    if (scalar(element, out)) continue;
    if (!element.is_array()) return fail(expected + "an array holding " + jsonTypeName(element));
    for (const auto& v : element) {
      if (!scalar(v, out)) return fail(expected + "an array holding " + jsonTypeName(v));
    }
  }
  return inRange(std::move(out));
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool validName(std::string_view name) {
  const auto open = name.find('[');
  const auto base = name.substr(0, open);
  if (base.empty() || !(std::isalpha(static_cast<unsigned char>(base[0])) || base[0] == '_')) return false;
  for (char c : base) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  if (open == std::string_view::npos) return true;
  const auto index = name.substr(open + 1);
  if (index.size() < 2 || index.back() != ']') return false;
  return std::all_of(index.begin(), index.end() - 1, [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// "line:column" of the byte the parser stopped at (nlohmann counts from 1).
std::string parseErrorPosition(std::string_view text, std::size_t byte) {
  const std::size_t stop = std::min<std::size_t>(byte > 0 ? byte - 1 : 0, text.size());
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < stop; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(int(stop - lineStart) + 1);
}

// nlohmann's message without its "[json.exception.parse_error.101] parse
// error at line 3, column 14: " preamble, which repeats the position.
std::string parseErrorDetail(std::string detail) {
  if (const auto p = detail.find("parse error"); p != std::string::npos) {
    if (const auto colon = detail.find(": ", p); colon != std::string::npos) detail = detail.substr(colon + 2);
  }
  return detail;
}

}  // namespace

std::string presetJson(const UniformTable& table, const std::vector<TextureChoice>& textures) {
  ordered_json out = ordered_json::object();
  for (const auto& e : table.entries()) {
    if (e.appFed || e.components == 0 || e.value.empty()) continue;
    if (isTextureSlot(e)) {
      // Its unit is the app's choice; what the user chose is the image.
      const auto it = std::find_if(textures.begin(), textures.end(), [&](const auto& t) { return t.uniform == e.name; });
      if (it != textures.end()) out[e.name] = textureJson(*it);
      continue;
    }
    const bool sampler = e.widget == WidgetKind::Sampler;
    if (e.value.size() == 1 && !e.isArray) {
      out[e.name] = component(e.value[0], e.kind, sampler);
    } else {
      ordered_json list = ordered_json::array();
      for (double v : e.value) list.push_back(component(v, e.kind, sampler));
      out[e.name] = std::move(list);
    }
  }
  return out.dump(2);
}

Status savePreset(const std::filesystem::path& path, const UniformTable& table,
                  const std::vector<TextureChoice>& textures) {
  std::vector<TextureChoice> relative = textures;
  for (auto& t : relative) t.file = relativeTo(t.file, path.parent_path());
  return writeFileAtomically(path, presetJson(table, relative) + "\n");
}

PresetLoad applyPresetJson(std::string_view text, std::string_view where, UniformTable& table) {
  PresetLoad load;
  const std::string prefix(where);
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    load.problems.push_back(prefix + ":" + parseErrorPosition(text, e.byte) + ": not valid JSON: " +
                            parseErrorDetail(e.what()));
    return load;
  } catch (const json::exception& e) {
    // The parser throws more than parse errors: a number too large for a
    // double ("1e999") is out_of_range, and must not end the program.
    load.problems.push_back(prefix + ": not usable JSON: " + parseErrorDetail(e.what()));
    return load;
  }
  if (!j.is_object()) {
    load.problems.push_back(prefix + ": a preset is a JSON object of uniform name -> value, but this file holds " +
                            std::string(j.is_array() ? "an array" : std::string("a ") + j.type_name()));
    return load;
  }
  load.readable = true;
  // ordered_json keeps the text's order, so problems are reported in it.
  for (const auto& [name, value] : j.items()) {
    if (value.is_object()) {
      auto texture = textureFromJson(name, value);
      if (texture) load.textures.push_back(std::move(*texture));
      else load.problems.push_back(prefix + ": " + texture.error());
      continue;
    }
    auto numbers = numbersOf(name, value);
    if (!numbers) {
      load.problems.push_back(prefix + ": " + numbers.error());
      continue;
    }
    if (auto status = table.set(name, *numbers); !status) {
      load.problems.push_back(prefix + ": " + status.error());
      continue;
    }
    load.applied.push_back(name);
  }
  return load;
}

PresetLoad loadPreset(const std::filesystem::path& path, UniformTable& table) {
  auto text = readTextFile(path);
  if (!text) {
    PresetLoad load;
    load.problems.push_back(text.error());
    return load;
  }
  PresetLoad load = applyPresetJson(*text, path.string(), table);
  for (auto& t : load.textures)
    if (t.file.is_relative()) t.file = (path.parent_path() / t.file).lexically_normal();
  return load;
}

std::filesystem::path presetPathFor(const std::filesystem::path& fragmentShader) {
  std::filesystem::path out = fragmentShader;
  out += ".preset.json";
  return out;
}

Result<std::pair<std::string, std::vector<double>>> parseSetArgument(std::string_view argument) {
  const std::string quoted = "--set " + std::string(argument);
  const auto equals = argument.find('=');
  if (equals == std::string_view::npos) {
    return fail(quoted + ": expected name=value[,value...], e.g. --set shininess=64 or --set materialDiffuse=0.2,0.4,1");
  }
  const auto name = trim(argument.substr(0, equals));
  if (name.empty()) return fail(quoted + ": the uniform name before '=' is missing");
  if (!validName(name)) {
    return fail(quoted + ": '" + std::string(name) + "' is not a uniform name (letters, digits and _, optionally [index])");
  }
  const auto list = argument.substr(equals + 1);
  if (trim(list).empty()) return fail(quoted + ": no value after '='");
  std::vector<double> values;
  std::size_t start = 0;
  int index = 1;
  while (true) {
    const auto comma = list.find(',', start);
    const auto part = trim(list.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (part.empty()) return fail(quoted + ": value " + std::to_string(index) + " is empty");
    std::string lowered(part);
    for (char& c : lowered) c = char(std::tolower(static_cast<unsigned char>(c)));
    auto v = parseNumber(lowered == "true" || lowered == "false" ? std::string_view(lowered) : part);
    if (!v) return fail(quoted + ": '" + std::string(part) + "' is not a number or true/false");
    values.push_back(*v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
    ++index;
  }
  return std::pair(std::string(name), std::move(values));
}

}  // namespace ps::live
