#pragma once
// Checks after every step that the run is still physical: finite values, every particle inside the
// domain, linear solves converged. A failure names the step, the quantity and the particles.
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/particles.hpp"
#include "sim/settings.hpp"
#include "sim/stepper.hpp"

namespace fibresph {

class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(long step, double time, std::string quantity, std::vector<int> particles,
                   const std::string& detail);
  long step() const { return step_; }
  double time() const { return time_; }
  const std::string& quantity() const { return quantity_; }
  const std::vector<int>& particles() const { return particles_; }

 private:
  long step_;
  double time_;
  std::string quantity_;
  std::vector<int> particles_;
};

// Throws InstabilityError for the first failed check.
template <int D>
void check_step(const ParticleSet<D>& particles, const SimulationSettings<D>& settings,
                const StepReport& report, long step, double time);

}  // namespace fibresph
