#pragma once
// Small fixed-size vector types, with the dimension D (2 or 3) as a template parameter.
#include <Eigen/Core>

namespace fibresph {

template <int D> using Vec = Eigen::Matrix<double, D, 1>;
template <int D> using Mat = Eigen::Matrix<double, D, D>;
// One column per particle: each field of the particle store is its own array.
template <int D> using VecArray = Eigen::Matrix<double, D, Eigen::Dynamic>;

}  // namespace fibresph
