#pragma once
// SPH smoothing kernels with support radius 2h (../shared/reference/VALIDATION.md section 6, "Kernels").
#include <cmath>
#include <string>
#include <vector>

#include "sim/registry.hpp"
#include "sim/vec.hpp"

namespace fibresph {

enum class KernelType { wendland_c2, cubic_spline };

// The kernels by name (kernel.type), each with its part of docs/scene-format.md.
const std::vector<StepsEntry<KernelType>>& kernel_types();
KernelType kernel_type_from_name(const std::string& name);  // throws std::invalid_argument
const char* to_string(KernelType type);

template <int D>
class Kernel {
 public:
  Kernel(KernelType type, double h);

  KernelType type() const { return type_; }
  double h() const { return h_; }
  double support() const { return support_; }

  double value(double r) const {
    if (r >= support_) return 0.0;  // r, not r / h: exactly zero from the support on
    const double q = r * inv_h_;
    if (type_ == KernelType::wendland_c2) {
      const double t = 1.0 - 0.5 * q;
      return alpha_ * t * t * t * t * (2.0 * q + 1.0);
    }
    if (q < 1.0) return alpha_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return alpha_ * 0.25 * t * t * t;
  }

  // dW/dr divided by r, so that grad_a W_ab = gradient_factor(r) * (x_a - x_b). Wendland's
  // dW/dq = -5 q t^3 carries the factor q = r / h, so its quotient by r needs no division.
  double gradient_factor(double r) const {
    if (r >= support_ || r <= 0.0) return 0.0;
    const double q = r * inv_h_;
    if (type_ == KernelType::wendland_c2) {
      const double t = 1.0 - 0.5 * q;
      return -5.0 * alpha_ * inv_h_ * inv_h_ * t * t * t;
    }
    if (q < 1.0) return alpha_ * inv_h_ * inv_h_ * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    return -0.75 * alpha_ * inv_h_ * t * t / r;
  }

 private:
  KernelType type_;
  double h_;
  double inv_h_;
  double support_;
  double alpha_;
};

// The SPH Laplacian sum_b 2 V_b (f_a - f_b)(-r.grad W) / (r^2 + eps^2) is exact for quadratic f only
// when the second moment sum_b V_b (-r.grad W) r^2 / (r^2 + eps^2) equals D. On a lattice of spacing
// r0 it misses by a few per cent (2.6 % for Wendland C2 at h = 1.3 r0, plus the eps^2 term): this
// returns D over that lattice moment, the factor that makes the viscous and pressure Laplacians
// exact on the initial lattice.
template <int D>
double laplacian_normalisation(const Kernel<D>& kernel, double r0, double eps2);

// Calls visit(r2) with the squared distance of every point of the lattice of spacing r0 (the
// origin included, r2 = 0) within reach of the origin and a little beyond.
template <int D, class Visit>
void for_each_lattice_point(double r0, double reach, Visit visit) {
  const int n = static_cast<int>(std::ceil(reach / r0)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = (D == 3 ? -n : 0); k <= (D == 3 ? n : 0); ++k) {
        double r2 = i * i * r0 * r0 + j * j * r0 * r0;
        if (D == 3) r2 += k * k * r0 * r0;
        visit(r2);
      }
}

}  // namespace fibresph
