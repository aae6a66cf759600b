#include "sim/rheology.hpp"

#include <stdexcept>

namespace fibresph {

RheologyModel rheology_model_from_name(const std::string& name) {
  if (name == "newtonian") return RheologyModel::newtonian;
  if (name == "bingham") return RheologyModel::bingham;
  if (name == "herschel_bulkley") return RheologyModel::herschel_bulkley;
  throw std::invalid_argument("unknown rheology model '" + name + "'");
}

const char* to_string(RheologyModel model) {
  switch (model) {
    case RheologyModel::newtonian: return "newtonian";
    case RheologyModel::bingham: return "bingham";
    case RheologyModel::herschel_bulkley: return "herschel_bulkley";
  }
  return "unknown";
}

}  // namespace fibresph
