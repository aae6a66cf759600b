#pragma once
// Builds a simulation from one of the example scenes, with --set style overrides, for tests.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/simulation.hpp"

namespace fibresph::testing {

// A measured value for RecordProperty, in a form that keeps tiny numbers readable.
inline std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

inline std::string example_path(const std::string& name) { return std::string(FIBRESPH_SOURCE_DIR) + "/examples/" + name; }

// The scheme that holds a mix at rest and lets a flowing one stop (docs/validation.md, "Arrest and
// volume"): the predictor carries the pressure; the corrector takes the exact (kernel-corrected)
// gradient while the mix is calm and the symmetric one in violent flow (adaptive: a casting's pour,
// which the corrected form alone does not survive); the PPE keeps the packing (volume relaxation
// 0.01 s). Air pockets enclosed by the mix are free surfaces, as in the paper's scheme: holding
// them at the pressure around them (pressure.hold_enclosed_voids) threw mix out of a splashing
// pour as the pockets burst (docs/validation.md).
inline std::vector<std::string> arrest_scheme() {
  return {"pressure.scheme=carried", "pressure.gradient=adaptive", "pressure.volume_relaxation=0.01"};
}

// The paper's scheme (the program's defaults): the plain projection with the symmetric gradient.
inline std::vector<std::string> paper_scheme() {
  return {"pressure.scheme=plain", "pressure.gradient=symmetric", "pressure.volume_relaxation=0"};
}

template <int D>
std::unique_ptr<Simulation<D>> make_simulation(const std::string& example, const std::vector<std::string>& overrides = {}) {
  auto c = io::make_case<D>(io::load_scene(example_path(example), overrides));
  return std::make_unique<Simulation<D>>(c.setup.settings, std::move(c.particles));
}

}  // namespace fibresph::testing
