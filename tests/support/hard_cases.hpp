#pragma once
// The hard cases of issues 6 and 7: the paper's square casting (examples/paper/square_gap50_uhpscc1.json)
// at coarse resolution (r0 = 10 mm unless a case says otherwise), pushed to the ends of the material
// and geometry ranges. Shared by the stability test (tests/validation/test_hard_cases.cpp), which
// checks that each runs to its end, and the benchmark (bench/), which reports the dt reached and
// the solver iterations.
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace fibresph::testing {

struct HardCase {
  std::string name;
  std::vector<std::string> overrides;
  double end = 1.5;
  friend void PrintTo(const HardCase& c, std::ostream* os) { *os << c.name; }

  // The scene overrides of the run: the case's own, its end time, no early stop at rest (the
  // whole time is run, even where the mix rests), and r0 = 10 mm unless the case sets it.
  std::vector<std::string> run_overrides() const {
    auto all = overrides;
    all.push_back(io::assignment("time.end", end));
    all.push_back("time.rest_speed=0");
    if (std::none_of(all.begin(), all.end(), [](const std::string& o) { return o.rfind("resolution.r0", 0) == 0; }))
      all.push_back("resolution.r0=0.01");
    return all;
  }
};

inline const std::vector<HardCase>& hard_cases() {
  static const std::vector<HardCase> cases = {
      {"stiff_regularisation_m_1e7", {"material.m=1e7"}},
      {"soft_regularisation_m_1e2", {"material.m=100"}},
      {"yield_stress_holds_everything", {"material.tau0=5000"}, 1.0},
      {"paste_eta_1000", {"material.eta=1000"}, 2.0},
      {"nearly_inviscid_eta_0_01", {"material.eta=0.01"}},
      {"drop_300_mm", {"hoppers.0.outlet_centre=[0.1,0.5]", "domain.max=[0.35,0.85]"}},
      {"outlet_3_r0_wide", {"hoppers.0.outlet_width=0.03", "hoppers.0.height=0.35", "domain.max=[0.35,0.7]"}},
      {"fibres_at_10_percent", {"resolution.r0=0.005", "fibres.volume_fraction=0.1"}, 0.5}};
  return cases;
}

}  // namespace fibresph::testing
