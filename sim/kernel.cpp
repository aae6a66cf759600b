#include "sim/kernel.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace fibresph {

const std::vector<StepsEntry<KernelType>>& kernel_types() {
  static const std::vector<StepsEntry<KernelType>> entries{
      {"wendland_c2", "Wendland's C2 (free of the pairing instability: Dehnen & Aly 2012)", KernelType::wendland_c2},
      {"cubic_spline", "Monaghan's cubic B-spline", KernelType::cubic_spline},
  };
  return entries;
}

KernelType kernel_type_from_name(const std::string& name) { return entry_steps(kernel_types(), name, "kernel"); }

const char* to_string(KernelType type) { return entry_name(kernel_types(), type); }

template <int D>
Kernel<D>::Kernel(KernelType type, double h) : type_(type), h_(h), inv_h_(1.0 / h), support_(2.0 * h) {
  const double pi = 3.14159265358979323846;
  const double hd = D == 2 ? h * h : h * h * h;
  if (type == KernelType::wendland_c2)
    alpha_ = (D == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi)) / hd;
  else
    alpha_ = (D == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi) / hd;
}

template <int D>
double laplacian_normalisation(const Kernel<D>& kernel, double r0, double eps2) {
  const double volume = std::pow(r0, D);
  double moment = 0.0;
  for_each_lattice_point<D>(r0, kernel.support(), [&](double r2) {
    if (r2 > 0.0) moment += volume * (-kernel.gradient_factor(std::sqrt(r2))) * r2 * r2 / (r2 + eps2);
  });
  return D / moment;
}

template double laplacian_normalisation<2>(const Kernel<2>&, double, double);
template double laplacian_normalisation<3>(const Kernel<3>&, double, double);
template class Kernel<2>;
template class Kernel<3>;

}  // namespace fibresph
