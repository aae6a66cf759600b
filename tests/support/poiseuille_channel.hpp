#pragma once
// Overrides of examples/poiseuille_bingham_2d.json for a channel of `across` particles over 2H and
// a body force giving the plug ratio xi = tau0 / (f H). Shared by the validation test and the bench.
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace fibresph::testing {

struct PoiseuilleChannel {
  static constexpr double H = 0.05, rho = 2400.0, eta = 50.0, tau0 = 200.0, m = 1000.0;
  int across = 40;
  double xi = 0.25;
  double yield_stress = tau0;  // 0 for the Newtonian channel

  double r0() const { return 2 * H / across; }
  double body_force() const { return tau0 / (xi * H); }  // f [N/m^3]

  std::vector<std::string> overrides() const {
    const double length = 10 * r0();
    auto vec = [](double a, double b) { return "[" + std::to_string(a) + "," + std::to_string(b) + "]"; };
    return {io::assignment("resolution.r0", r0()),
            "domain.max=" + vec(length, 0.07),
            "walls.0.max=" + vec(length, H),
            "fluid.0.max=" + vec(length, H),
            "gravity=" + vec(body_force() / rho, 0.0),
            io::assignment("material.tau0", yield_stress)};
  }
};

}  // namespace fibresph::testing
