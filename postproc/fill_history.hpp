#pragma once
// How the mould filled, from metrics.csv: fill fraction, equivalent fill level and the mix's lowest
// point against time, and when the mould was full (fill fraction >= postprocess.full_fraction) or
// where the flow stopped short of it.
#include <vector>

namespace fibresph::postproc {

struct FillSample {
  double time = 0.0, fill_fraction = 0.0, fill_level = 0.0, hopper_mass = 0.0, front_y = 0.0;
};

struct FillSummary {
  bool casting = false;        // metrics.csv has the casting's columns
  double final_fraction = 0.0;
  double full_time = -1.0;     // first time the fill fraction reached the full fraction; -1 never
  // First time it reached 95 % of its final value: the fill time of a mould that stopped short.
  double settled_time = -1.0;
  double end_time = 0.0;
  double final_hopper_mass = 0.0, initial_hopper_mass = 0.0;
};

FillSummary summarise_fill(const std::vector<FillSample>& history, double full_fraction);

}  // namespace fibresph::postproc
