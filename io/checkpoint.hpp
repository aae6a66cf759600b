#pragma once
// Binary checkpoints of a running simulation (DIR/checkpoint/), from which `fibresph resume`
// continues exactly as the run would have gone on: the whole particle set and the time loop's
// state (sim/simulation.hpp SimulationState), amg_pcg's kept multigrid hierarchies included (as the
// matrices they were built for, sim/linear_solver.hpp KeptPreconditioner), so that the resumed
// run's solves go as the uninterrupted run's, bit for bit. The hierarchies start afresh at every
// frame, so a frame's checkpoint carries none; one written between frames (--checkpoint-every,
// a signal) does. A checkpoint is written atomically and carries a
// format version and a CRC-32 of its contents, so that a truncated, corrupted or foreign file is
// refused with the reason, and the previous good checkpoint is used instead.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace fibresph::io {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// 4: rigid inclusions; 5: the yield stress multiplier; 6: the solvers' kept preconditioners;
// 7: a kept preconditioner without its stale flag (a stale one is never kept)
constexpr unsigned checkpoint_format_version = 7;

template <int D>
struct Checkpoint {
  std::string scene_name;
  SimulationState state;
  ParticleSet<D> particles;
};

template <int D>
void write_checkpoint(const std::filesystem::path& path, const std::string& scene_name, const ParticleSet<D>& particles,
                      const SimulationState& state);

// Throws CheckpointError naming the file and what is wrong: not a checkpoint, another format
// version, another dimension, truncated, checksum mismatch.
template <int D>
Checkpoint<D> read_checkpoint(const std::filesystem::path& path);

// The checkpoints of a run folder: DIR/checkpoint/step_<step>.ckpt, the newest few kept.
class CheckpointStore {
 public:
  explicit CheckpointStore(std::filesystem::path run_dir, int keep = 3);
  template <int D>
  std::filesystem::path save(const std::string& scene_name, const ParticleSet<D>& particles, const SimulationState& state);
  // Newest first.
  std::vector<std::filesystem::path> list() const;
  // The newest checkpoint that reads back whole; each one refused on the way is described in
  // `refused`. Throws CheckpointError when none is valid.
  template <int D>
  Checkpoint<D> newest_valid(std::vector<std::string>* refused = nullptr) const;
  std::filesystem::path folder() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int keep_;
};

}  // namespace fibresph::io
