#include "io/vtk_writers.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "io/atomic_file.hpp"

namespace fibresph::io {

void write_vtu(const std::filesystem::path& path, const ParticleFrame& frame) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(frame.points);
  for (int i = 0; i < frame.points; ++i)
    points->SetPoint(i, frame.positions[3 * i], frame.positions[3 * i + 1], frame.positions[3 * i + 2]);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(frame.points, frame.points);
  for (vtkIdType i = 0; i < frame.points; ++i) cells->InsertNextCell(1, &i);
  grid->SetCells(VTK_VERTEX, cells);
  for (const auto& array : frame.arrays) {
    vtkNew<vtkDoubleArray> data;
    data->SetName(array.name.c_str());
    data->SetNumberOfComponents(array.components);
    data->SetNumberOfTuples(frame.points);
    std::copy(array.values.begin(), array.values.end(), data->GetPointer(0));
    grid->GetPointData()->AddArray(data);
  }
  if (frame.find("velocity")) grid->GetPointData()->SetActiveVectors("velocity");
  if (frame.find("pressure")) grid->GetPointData()->SetActiveScalars("pressure");

  write_atomically(path, [&](const std::filesystem::path& temporary) {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) throw std::runtime_error("VTK writer failed");
  });
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  std::ostringstream out;
  out.precision(12);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const auto& e : entries)
    out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path, out.str());
}

ParticleSeries::ParticleSeries(std::filesystem::path directory, std::string stem)
    : directory_(std::move(directory)), stem_(std::move(stem)) {
  std::filesystem::create_directories(directory_ / stem_);
}

void ParticleSeries::add(const ParticleFrame& frame) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06zu.vtu", stem_.c_str(), entries_.size());
  const std::string relative = stem_ + "/" + name;
  write_vtu(directory_ / relative, frame);
  // A later frame at the same time (the last good state of an unstable run) replaces nothing.
  entries_.push_back({frame.time, relative});
  write_pvd(pvd_path(), entries_);
}

}  // namespace fibresph::io
