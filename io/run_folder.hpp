#pragma once
// Reading a run folder back (post-processing, tests): the .pvd time series, the frames they list
// (.vtu particles, .vtp fibres, .vti fields) with VTK's own readers, and metrics.csv. Every reader
// throws RunFolderError naming the file and what is wrong with it.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/fibre_frame.hpp"
#include "io/image_frame.hpp"
#include "io/particle_frame.hpp"
#include "io/vtk_writers.hpp"

namespace fibresph::io {

class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Entries of a .pvd collection, in file order; file names stay relative to the .pvd's folder.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& path);

ParticleFrame read_vtu(const std::filesystem::path& path);
FibreFrame read_vtp(const std::filesystem::path& path);
ImageFrame read_vti(const std::filesystem::path& path);

// A CSV file with a header row of names and rows of numbers.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
  std::vector<double> values(const std::string& name) const;  // throws when absent
};
CsvTable read_csv(const std::filesystem::path& path);

}  // namespace fibresph::io
