#pragma once
// Generalised-Newtonian laws behind one small interface (paper eq. 1 and 4).
//   Newtonian:                mu = eta
//   Bingham (Papanastasiou):  tau = eta gd + tau0 (1 - exp(-m gd)),  mu = eta + tau0 (1 - exp(-m gd)) / gd
//   Herschel-Bulkley:         tau = K gd^n + tau0 (1 - exp(-m gd)),  K = eta, gd floored at 1/m in gd^(n-1)
// mu has the finite limit eta + m tau0 at gd = 0 (Bingham); mu_max, when positive, caps mu (bi-viscosity).
#include <cmath>
#include <string>

namespace fibresph {

enum class RheologyModel { newtonian, bingham, herschel_bulkley };

RheologyModel rheology_model_from_name(const std::string& name);  // throws std::invalid_argument
const char* to_string(RheologyModel model);

struct Rheology {
  RheologyModel model = RheologyModel::newtonian;
  double eta = 1.0;    // plastic viscosity [Pa s] (consistency K [Pa s^n] for Herschel-Bulkley)
  double tau0 = 0.0;   // yield stress [Pa]
  double m = 1.0e4;    // Papanastasiou exponent [s]
  double n = 1.0;      // Herschel-Bulkley exponent [-]
  double mu_max = 0.0; // cap on mu [Pa s]; 0 = no cap

  bool is_newtonian() const { return model == RheologyModel::newtonian; }

  // (1 - exp(-m gd)) / gd, written to stay exact as gd -> 0 (limit m).
  double yield_factor(double gd) const {
    const double x = m * gd;
    return x < 1e-12 ? m * (1.0 - 0.5 * x) : -std::expm1(-x) / gd;
  }

  double effective_viscosity(double gd) const {
    double mu = eta;
    if (model == RheologyModel::bingham) {
      mu = eta + tau0 * yield_factor(gd);
    } else if (model == RheologyModel::herschel_bulkley) {
      const double g = std::max(gd, 1.0 / m);
      mu = eta * std::pow(g, n - 1.0) + tau0 * yield_factor(gd);
    }
    return mu_max > 0.0 ? std::min(mu, mu_max) : mu;
  }

  // Shear-stress magnitude |tau| = mu(gd) gd.
  double shear_stress(double gd) const { return effective_viscosity(gd) * gd; }

  // The largest viscosity the law can produce (at gd = 0), for the explicit time-step limit (eq. 12).
  double max_viscosity() const {
    double mu = eta;
    if (model == RheologyModel::bingham) mu = eta + m * tau0;
    if (model == RheologyModel::herschel_bulkley) mu = eta * std::pow(1.0 / m, n - 1.0) + m * tau0;
    return mu_max > 0.0 ? std::min(mu, mu_max) : mu;
  }

  // Unyielded where the stress stays below the yield stress.
  bool unyielded(double gd) const { return tau0 > 0.0 && shear_stress(gd) < tau0; }
};

}  // namespace fibresph
