#include "sim/settings.hpp"

namespace fibresph {

const std::vector<StepsEntry<ViscosityScheme>>& viscosity_schemes() {
  static const std::vector<StepsEntry<ViscosityScheme>> entries{
      {"auto", "explicit in each step whose dt the explicit limit does not bound (water), implicit otherwise (a Bingham mix)",
       ViscosityScheme::automatic},
      {"implicit", "sparse solve, dt limited by CFL only", ViscosityScheme::implicit},
      {"explicit", "the paper's scheme, dt also <= alpha2 r0^2 rho / mu", ViscosityScheme::explicit_},
  };
  return entries;
}

ViscosityScheme viscosity_scheme_from_name(const std::string& name) {
  return entry_steps(viscosity_schemes(), name, "viscosity scheme");
}
const char* to_string(ViscosityScheme scheme) { return entry_name(viscosity_schemes(), scheme); }

const std::vector<StepsEntry<CflSpeed>>& cfl_speeds() {
  static const std::vector<StepsEntry<CflSpeed>> entries{
      {"relative",
       "a particle's largest speed relative to its neighbours within the support (to a wall: along its normal), and "
       "its own speed up to the viscous speed mu / (rho r0), where the cell Reynolds number is 1: water sliding up a "
       "wall as one body does not bound the step, a viscous mix keeps the paper's bound; spray does not count",
       CflSpeed::relative},
      {"absolute", "the paper's V_max, the largest speed of a particle that is not spray", CflSpeed::absolute},
  };
  return entries;
}

CflSpeed cfl_speed_from_name(const std::string& name) { return entry_steps(cfl_speeds(), name, "CFL speed"); }
const char* to_string(CflSpeed speed) { return entry_name(cfl_speeds(), speed); }

const std::vector<StepsEntry<PressureGradient>>& pressure_gradients() {
  static const std::vector<StepsEntry<PressureGradient>> entries{
      {"symmetric",
       "sum V_b (p_a + p_b) grad W (Cummins & Rudman 1999; pair forces equal and opposite, stable in splashes and wall "
       "impact)",
       PressureGradient::symmetric},
      {"corrected",
       "the kernel-corrected difference form (exact for linear fields, unstable in thin sheets and impacts; negative "
       "pressure between mix particles counts as zero where there is a free surface; exact at rest, the choice for a "
       "yield-stress mix that must stop)",
       PressureGradient::corrected},
      {"adaptive",
       "corrected while the mix's rms speed is below pressure.calm_speed and symmetric from three times it (a casting: "
       "symmetric through its pour, corrected as it comes to rest)",
       PressureGradient::adaptive},
  };
  return entries;
}

PressureGradient pressure_gradient_from_name(const std::string& name) {
  return entry_steps(pressure_gradients(), name, "pressure gradient");
}
const char* to_string(PressureGradient form) { return entry_name(pressure_gradients(), form); }

}  // namespace fibresph
