#pragma once
// VTK XML output for ParaView: one .vtu per frame (binary, zlib-compressed, appended) and a .pvd
// collection rewritten after every frame, so a run stopped at any moment opens with all finished
// frames. Every file is written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "io/fibre_frame.hpp"
#include "io/image_frame.hpp"
#include "io/particle_frame.hpp"

namespace fibresph::io {

// Writes frame as an unstructured grid of vertex cells (ParaView shows points with any filter).
void write_vtu(const std::filesystem::path& path, const ParticleFrame& frame);

// Writes fibres as a polydata of line cells (one per fibre) with their cell arrays.
void write_vtp(const std::filesystem::path& path, const FibreFrame& frame);

// Writes a field on a regular grid as image data with cell arrays; hidden cells are marked in
// vtkGhostType (HIDDENCELL), which ParaView and VTK's filters respect.
void write_vti(const std::filesystem::path& path, const ImageFrame& frame);

struct PvdEntry {
  double time;
  std::string file;  // relative to the .pvd
};

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

// A time series: frames named <stem>_<index>.<extension> in a subfolder <stem>/ next to
// <stem>.pvd, the .pvd rewritten after every frame.
class PvdSeries {
 public:
  PvdSeries(std::filesystem::path directory, std::string stem, std::string extension);
  const std::vector<PvdEntry>& entries() const { return entries_; }
  std::filesystem::path pvd_path() const { return directory_ / (stem_ + ".pvd"); }
  // A resumed run: the frames written up to `time` stay listed (later ones are dropped and their
  // files written again), and numbering goes on after them.
  void resume(double time);

 protected:
  // Path of the next frame's file, relative to the .pvd's folder.
  std::string next_file() const;
  void record(double time, const std::string& relative);
  std::filesystem::path directory_;

 private:
  std::string stem_, extension_;
  std::vector<PvdEntry> entries_;
};

class ParticleSeries : public PvdSeries {
 public:
  ParticleSeries(std::filesystem::path directory, std::string stem) : PvdSeries(std::move(directory), std::move(stem), "vtu") {}
  void add(const ParticleFrame& frame);
};

class FibreSeries : public PvdSeries {
 public:
  FibreSeries(std::filesystem::path directory, std::string stem) : PvdSeries(std::move(directory), std::move(stem), "vtp") {}
  void add(const FibreFrame& frame);
};

class ImageSeries : public PvdSeries {
 public:
  ImageSeries(std::filesystem::path directory, std::string stem) : PvdSeries(std::move(directory), std::move(stem), "vti") {}
  void add(const ImageFrame& frame);
};

}  // namespace fibresph::io
