#include "postproc/fill_history.hpp"

namespace fibresph::postproc {

FillSummary summarise_fill(const std::vector<FillSample>& history, double full_fraction) {
  FillSummary s;
  if (history.empty()) return s;
  s.casting = true;
  s.final_fraction = history.back().fill_fraction;
  s.end_time = history.back().time;
  s.initial_hopper_mass = history.front().hopper_mass;
  s.final_hopper_mass = history.back().hopper_mass;
  for (const auto& h : history) {
    if (s.full_time < 0.0 && h.fill_fraction >= full_fraction) s.full_time = h.time;
    if (s.settled_time < 0.0 && h.fill_fraction >= 0.95 * s.final_fraction && s.final_fraction > 0.0) s.settled_time = h.time;
  }
  return s;
}

}  // namespace fibresph::postproc
