#pragma once
// The cases of the speed-against-error suite (issue 6). Each sweeps its resolution levels (a factor
// 2 apart in r0) and its variants, at every thread count asked for, and returns one Measurement per
// run, its reference run included.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "measurement.hpp"

namespace fibresph::bench {

struct Options {
  bool smallest = false;             // the smallest level only, with a reference one level finer
  std::vector<int> threads{1};
  std::vector<std::string> variants;  // run only these (empty: all of the case's)
  long explicit_steps = 0;            // steps of an extrapolated explicit run; 0 = the case's default
  std::vector<double> levels;         // r0 of the levels of the cases swept in r0 (empty: the case's)
  double reference_r0 = 0.0;          // r0 of their reference run; 0 = half the finest level
  // Each case's reference, by case name, read instead of running it: a saved reference file
  // (bench/saved_reference), or for the casting a finished `fibresph run` folder of its scene at
  // the reference r0. A case not named here runs its reference.
  std::map<std::string, std::string> references;
  // The casting case's scene file (empty: examples/paper/square_gap50_uhpscc1.json): another
  // casting, or the same one at other settings (a shorter time.end for a quick look).
  std::string casting_scene;
  // The casting's run folder may still be running: the sweep goes first, then the bench waits
  // for the run to finish (and gives up when it makes no progress for 10 minutes).
  bool wait_for_reference = false;
  // Where each case writes its reference as a saved reference file (empty: nowhere), and the
  // commit, machine and date written into it.
  std::string save_references;
  std::string provenance;
  std::function<void(const Measurement&)> report;  // called after each run, for live output
};

struct Case {
  std::string name;
  std::string description;  // what is run and what the error measures
  std::function<std::vector<Measurement>(const Options&)> run;
};

// poiseuille, dam_break, hydrostatic, casting, peer_dam_break, scaling, hard_cases.
const std::vector<Case>& cases();

}  // namespace fibresph::bench
