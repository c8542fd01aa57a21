#pragma once
// Reads one JSON object of a scene file, field by field, keeping the first
// problem with the file and the JSON path it is at ("a.json: objects[2].mesh:
// ..."); once there is one, later reads do nothing. Private to the scene
// module: it is the only code that sees nlohmann here.
#include <initializer_list>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace ps::scene {

using json = nlohmann::ordered_json;

class JsonReader {
 public:
  // at: the object's JSON path ("" for the top, "objects[2]"); problem is shared by every reader of one file.
  JsonReader(const json& object, std::string file, std::string at, std::string* problem);

  bool ok() const { return problem_->empty(); }
  // A reader of a nested object at that JSON path, sharing the problem.
  JsonReader nested(const json& object, std::string at) const { return {object, file_, std::move(at), problem_}; }
  const json* find(const char* name) const;
  // A problem at this object's field, or at the object itself when name is empty.
  void problem(std::string_view name, const std::string& what);
  void wrongType(std::string_view name, const json& value, const char* expected);
  std::string pathOf(std::string_view name) const;
  // Every field of the object is one of these; another is a problem (a typo,
  // most likely), named with the fields it may have.
  void onlyFields(std::initializer_list<const char*> names);

  // Each leaves `out` alone when the field is absent (required: a problem).
  void read(const char* name, std::string& out, bool required = false);
  void read(const char* name, float& out);
  void read(const char* name, int& out, int lo, int hi);
  void read(const char* name, bool& out);
  void read(const char* name, glm::vec3& out);
  // A nested object; nullptr when absent or after a problem.
  const json* object(const char* name);

  static std::string article(const json& value);

 private:
  const json& object_;
  std::string file_;
  std::string at_;
  std::string* problem_;
};

}  // namespace ps::scene
