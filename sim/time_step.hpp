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
};

template <int D>
TimeStepLimits time_step(const SimulationSettings<D>& s, double max_speed, double max_viscosity) {
  TimeStepLimits limits;
  if (s.fixed_dt > 0.0) {
    limits.dt = s.fixed_dt;
    return limits;
  }
  if (max_speed > 0.0) limits.cfl = s.alpha1 * s.r0 / max_speed;
  if (s.viscosity_scheme == ViscosityScheme::explicit_ && max_viscosity > 0.0)
    limits.viscous = s.alpha2 * s.r0 * s.r0 * s.density / max_viscosity;
  const double g = s.gravity.norm();
  if (g > 0.0) limits.force = s.force_coefficient * std::sqrt(s.h() / g);
  limits.dt = std::min({limits.cfl, limits.viscous, limits.force});
  if (s.max_dt > 0.0) limits.dt = std::min(limits.dt, s.max_dt);
  if (!std::isfinite(limits.dt)) limits.dt = s.output_interval;  // nothing moves and nothing pulls
  return limits;
}

}  // namespace fibresph
