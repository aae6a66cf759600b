#pragma once
// Time-step size, paper eq. 12: dt = min(alpha1 r0 / V_max, alpha2 r0^2 rho / mu), the viscous
// limit only for explicit viscosity, plus the usual body-force limit c sqrt(h / |g|) (../shared/reference/VALIDATION.md
// section 7), which bounds the first steps of a flow that starts from rest. V is the speed
// time.cfl_speed names (sim/flow_speeds.hpp: by default the particles' speed relative to their
// neighbours), and the reach bound c_r r0 / |u|_max keeps every particle's move shorter than the
// support.
//
// With the symmetric pressure gradient of the corrector, -1/rho sum V_b (p_a + p_b) grad W, one more
// (max_pressure > 0 in time_step only for a step that takes it):
// its part -2 p_a / rho sum V_b grad W is zero on a regular lattice but pushes particles apart
// wherever they bunch, as the pressure of a weakly compressible fluid with c^2 = 2 p / rho would.
// That stiffness is not seen by the PPE, so an explicit wave CFL bound applies,
// dt <= c_p h / sqrt(2 p_max / rho). Its ratio to the body-force limit falls as sqrt(h g) / c, so
// coarse runs keep it unawares and fine ones break it (docs/code-notes.md, "The symmetric
// gradient's wave limit").
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/settings.hpp"

namespace fibresph {

struct TimeStepLimits {
  double cfl = std::numeric_limits<double>::infinity();    // eq. 12 on the bulk
  double reach = std::numeric_limits<double>::infinity();  // c_r r0 / |u|_max (sim/flow_speeds.hpp)
  double viscous = std::numeric_limits<double>::infinity();
  double force = std::numeric_limits<double>::infinity();
  double pressure = std::numeric_limits<double>::infinity();  // the symmetric gradient's wave bound
  double dt = 0.0;
  bool explicit_viscosity = false;  // the viscous term of this step is explicit
};

template <int D>
TimeStepLimits time_step(const SimulationSettings<D>& s, double cfl_speed, double max_viscosity,
                         double max_pressure, double fastest_speed = 0.0) {
  TimeStepLimits limits;
  if (s.viscosity_scheme != ViscosityScheme::implicit && max_viscosity > 0.0)
    limits.viscous = s.alpha2 * s.r0 * s.r0 * s.density / max_viscosity;
  if (s.fixed_dt > 0.0) {
    limits.dt = s.fixed_dt;
    limits.explicit_viscosity = s.viscosity_scheme == ViscosityScheme::explicit_ ||
                                (s.viscosity_scheme == ViscosityScheme::automatic && limits.viscous >= limits.dt);
    return limits;
  }
  if (cfl_speed > 0.0) limits.cfl = s.alpha1 * s.r0 / cfl_speed;
  if (fastest_speed > 0.0) limits.reach = s.reach_coefficient * s.r0 / fastest_speed;
  const double g = s.gravity.norm();
  if (g > 0.0) limits.force = s.force_coefficient * std::sqrt(s.h() / g);
  if (max_pressure > 0.0)  // the caller passes 0 unless the step takes the symmetric gradient
    limits.pressure = s.pressure_coefficient * s.h() / std::sqrt(2.0 * max_pressure / s.density);
  limits.dt = std::min({limits.cfl, limits.reach, limits.force, limits.pressure});
  if (s.max_dt > 0.0) limits.dt = std::min(limits.dt, s.max_dt);
  if (!std::isfinite(limits.dt)) limits.dt = s.output_interval;  // nothing moves and nothing pulls
  if (s.viscosity_scheme == ViscosityScheme::explicit_) {
    limits.dt = std::min(limits.dt, limits.viscous);
    limits.explicit_viscosity = true;
  } else if (s.viscosity_scheme == ViscosityScheme::automatic) {
    limits.explicit_viscosity = limits.viscous >= limits.dt;
  }
  return limits;
}

// The step towards the next stop (a frame, a gate, the end): the remaining time in equal steps no
// longer than the limit, so that dt does not jump at a stop. A step cut short kicks a mix at rest:
// the projection leaves u_n a divergence of (dt_n / rho) (L - div grad) p_n, the mismatch of the
// PPE's Laplacian and the corrector's operators, and the next PPE divides it by its own dt. With
// equal steps dt only changes where its limit does (docs/code-notes.md, "Landing on a frame").
inline double landing_step(double limit, double remaining) {
  if (!(remaining > limit)) return remaining;
  if (!std::isfinite(remaining)) return limit;
  const double steps = std::ceil(remaining / limit * (1.0 - 1e-12));
  return remaining / steps;
}

// The first steps of a run whose scheme carries the pressure are short: 1/16, 1/8, 1/4, 1/2 of the
// limit, then the limit. The pressure the first step carries is the inviscid projection's
// (Stepper::initialise_pressure); the mix's equilibrium pressure differs from it where the yield
// stress carries part of the weight (a free face, a heavy body), and until the carried pressure
// has reached it, over a few steps, each step's predictor meets an imbalance that only its
// viscous stress resists and moves the mix by dt^2 times it (docs/validation.md, "The block's
// start", measures it).
inline double start_up_scale(long steps_taken, bool carries_pressure) {
  constexpr long ramp_steps = 4;
  if (!carries_pressure || steps_taken >= ramp_steps) return 1.0;
  return std::ldexp(1.0, static_cast<int>(steps_taken - ramp_steps));
}

}  // namespace fibresph
