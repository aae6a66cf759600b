#pragma once
// `fibresph postprocess DIR` (and the first part of `fibresph report`): turns a run folder into
// the answers an engineer wants, next to the run's own files:
//   orientation.pvd + orientation/*.vti  orientation-tensor field per output time (fibre scenes)
//   wall_distance.csv   fibres and mix against distance to the nearest wall, at the last frame
//   fibre_history.csv   per output time: fibres in the moulds, their share near walls, <|p_k|>
//   sections.csv        per output time and section: fibres crossing, per length (area), <|cos|>
//   fill.csv            fill fraction, fill level, hopper mass, lowest mix point against time
// Every file is written atomically.
#include <string>
#include <vector>

#include "postproc/fibre_statistics.hpp"
#include "postproc/fill_history.hpp"
#include "postproc/run_description.hpp"

namespace fibresph::postproc {

struct FibreSnapshot {
  double time = 0.0;
  int fibres_in_moulds = 0;
  double near_fibre_share = 0.0, near_mix_share = 0.0;  // within one fibre length of a wall
  double near_area_share = 0.0;                         // of the moulds' area there
  Eigen::Vector3d orientation_factor = Eigen::Vector3d::Zero();  // <|p_k|> of the fibres in the moulds
  double max_length_error = 0.0;
};

struct PostprocessSummary {
  int frames = 0;
  std::vector<FibreSnapshot> fibre_history;       // per output time (fibre scenes)
  WallDistanceStatistics final_wall_distance;     // at the last frame
  std::vector<std::vector<SectionCrossing>> sections;  // per output time, per section
  std::vector<double> section_times;
  std::vector<FillSample> fill;
  FillSummary fill_summary;
  std::vector<std::string> written;  // files written, relative to the run folder
};

// Recomputes everything from the files in run.dir; the particle and fibre frames pair up by time
// (both series are written at the same output times). `write_orientation` false keeps the
// orientation series a running simulation has already written.
PostprocessSummary postprocess_run(const RunDescription& run, bool write_orientation = true);

// The fibres' statistics at one time (also what the running simulation could call).
FibreSnapshot fibre_snapshot(const FibreSet& fibres, const MixSample& mix, const MouldWalls& walls, double time,
                             double slice_length);

}  // namespace fibresph::postproc
