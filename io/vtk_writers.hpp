#pragma once
// VTK XML output for ParaView: one .vtu per frame (binary, zlib-compressed, appended) and a .pvd
// collection rewritten after every frame, so a run stopped at any moment opens with all finished
// frames. Every file is written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "io/particle_frame.hpp"

namespace fibresph::io {

// Writes frame as an unstructured grid of vertex cells (ParaView shows points with any filter).
void write_vtu(const std::filesystem::path& path, const ParticleFrame& frame);

struct PvdEntry {
  double time;
  std::string file;  // relative to the .pvd
};

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

// A time series: frames named <stem>_<index>.vtu in a subfolder <stem>/ next to <stem>.pvd.
class ParticleSeries {
 public:
  ParticleSeries(std::filesystem::path directory, std::string stem);
  void add(const ParticleFrame& frame);
  const std::vector<PvdEntry>& entries() const { return entries_; }
  std::filesystem::path pvd_path() const { return directory_ / (stem_ + ".pvd"); }

 private:
  std::filesystem::path directory_;
  std::string stem_;
  std::vector<PvdEntry> entries_;
};

}  // namespace fibresph::io
