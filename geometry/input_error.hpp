#pragma once
// What seeding refuses, named in the terms of its own input (SeedingInput, Casting2D): the part
// ("fluid", "moulds", "hoppers", "cutouts", "polygons", "meshes", "fibres"), the item's index in it
// (-1: the part as a whole) and its field ("": the item as a whole). geometry/ knows no scene
// file; io::make_case says which scene key that is.
#include <stdexcept>
#include <string>
#include <utility>

namespace fibresph::geometry {

// Where in the seeding input something is: a part, an item of it, a field of the item.
struct InputPart {
  std::string part;
  int index = -1;
  std::string field;
};

class InputError : public std::invalid_argument {
 public:
  InputError(InputPart where, const std::string& message) : std::invalid_argument(message), where_(std::move(where)) {}
  const InputPart& where() const { return where_; }

 private:
  InputPart where_;
};

}  // namespace fibresph::geometry
