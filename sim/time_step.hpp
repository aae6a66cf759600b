#pragma once
// Time-step size, paper eq. 12: dt = min(alpha1 r0 / V_max, alpha2 r0^2 rho / mu), the viscous
// limit only for explicit viscosity, plus the usual body-force limit c sqrt(h / |g|) (VALIDATION.md
// section 7), which bounds the first steps of a flow that starts from rest.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/settings.hpp"

namespace fibresph {

struct TimeStepLimits {
  double cfl = std::numeric_limits<double>::infinity();
  double viscous = std::numeric_limits<double>::infinity();
  double force = std::numeric_limits<double>::infinity();
  double dt = 0.0;
  bool explicit_viscosity = false;  // the viscous term of this step is explicit
};

template <int D>
TimeStepLimits time_step(const SimulationSettings<D>& s, double max_speed, double max_viscosity) {
  TimeStepLimits limits;
  if (s.viscosity_scheme != ViscosityScheme::implicit && max_viscosity > 0.0)
    limits.viscous = s.alpha2 * s.r0 * s.r0 * s.density / max_viscosity;
  if (s.fixed_dt > 0.0) {
    limits.dt = s.fixed_dt;
    limits.explicit_viscosity = s.viscosity_scheme == ViscosityScheme::explicit_ ||
                                (s.viscosity_scheme == ViscosityScheme::automatic && limits.viscous >= limits.dt);
    return limits;
  }
  if (max_speed > 0.0) limits.cfl = s.alpha1 * s.r0 / max_speed;
  const double g = s.gravity.norm();
  if (g > 0.0) limits.force = s.force_coefficient * std::sqrt(s.h() / g);
  limits.dt = std::min(limits.cfl, limits.force);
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

}  // namespace fibresph
