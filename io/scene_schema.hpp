#pragma once
// Every scene key in one table: type, unit, default, allowed range and meaning. Validation,
// defaults, `fibresph keys` and docs/scene-format.md all come from it.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fibresph::io {

enum class KeyType { number, integer, boolean, string, vector, flags, faces, object_list, point_list };

struct KeySpec {
  std::string path;  // dotted; "[]" marks the items of a list: "walls[].condition"
  KeyType type = KeyType::number;
  nlohmann::json default_value;  // null: required (or no default, see `required`)
  bool required = false;
  std::optional<double> minimum, maximum;
  bool exclusive_minimum = false;
  std::vector<std::string> choices;  // for strings
  std::string unit;
  std::string doc;
};

const std::vector<KeySpec>& scene_schema();
const KeySpec* find_key(const std::string& schema_path);  // nullptr when unknown

// Markdown reference of every key (docs/scene-format.md is this text).
std::string scene_schema_markdown();

}  // namespace fibresph::io
