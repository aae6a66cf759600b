#include "io/vtk_writers.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkCellData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "io/atomic_file.hpp"
#include "io/run_folder.hpp"

namespace fibresph::io {

namespace {
// Binary, zlib-compressed, appended data, written under a temporary name and renamed.
template <class Writer, class Data>
void write_xml(const std::filesystem::path& path, Data& data) {
  write_atomically(path, [&](const std::filesystem::path& temporary) {
    vtkNew<Writer> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    if (writer->Write() != 1) throw std::runtime_error("VTK writer failed");
  });
}
}  // namespace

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

  write_xml<vtkXMLUnstructuredGridWriter>(path, grid);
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

void write_vtp(const std::filesystem::path& path, const FibreFrame& frame) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * frame.fibres);
  for (int i = 0; i < 2 * frame.fibres; ++i) points->SetPoint(i, frame.ends[3 * i], frame.ends[3 * i + 1], frame.ends[3 * i + 2]);
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(frame.fibres, 2 * frame.fibres);
  for (vtkIdType f = 0; f < frame.fibres; ++f) {
    const vtkIdType ends[2] = {2 * f, 2 * f + 1};
    lines->InsertNextCell(2, ends);
  }
  vtkNew<vtkPolyData> fibres;
  fibres->SetPoints(points);
  fibres->SetLines(lines);
  for (const auto& array : frame.cell_arrays) {
    vtkNew<vtkDoubleArray> data;
    data->SetName(array.name.c_str());
    data->SetNumberOfComponents(array.components);
    data->SetNumberOfTuples(frame.fibres);
    std::copy(array.values.begin(), array.values.end(), data->GetPointer(0));
    if (array.name == "angle" && array.components == 2) {
      data->SetComponentName(0, "polar");
      data->SetComponentName(1, "azimuth");
    }
    fibres->GetCellData()->AddArray(data);
  }
  if (frame.find("direction")) fibres->GetCellData()->SetActiveVectors("direction");
  if (frame.find("angle")) fibres->GetCellData()->SetActiveScalars("angle");
  write_xml<vtkXMLPolyDataWriter>(path, fibres);
}

const PointArray* ImageFrame::find(const std::string& name) const {
  for (const auto& a : cell_arrays)
    if (a.name == name) return &a;
  return nullptr;
}

void write_vti(const std::filesystem::path& path, const ImageFrame& frame) {
  vtkNew<vtkImageData> image;
  const int nz = frame.dimension == 2 ? 0 : frame.cells[2];
  image->SetExtent(0, frame.cells[0], 0, frame.cells[1], 0, nz);
  image->SetOrigin(frame.origin.data());
  image->SetSpacing(frame.spacing, frame.spacing, frame.spacing);
  const int n = frame.cell_count();
  if (image->GetNumberOfCells() != n) throw std::logic_error("write_vti: cell count does not match the extent");
  for (const auto& array : frame.cell_arrays) {
    if (static_cast<int>(array.values.size()) != n * array.components)
      throw std::logic_error("write_vti: array '" + array.name + "' has the wrong size");
    vtkNew<vtkDoubleArray> data;
    data->SetName(array.name.c_str());
    data->SetNumberOfComponents(array.components);
    data->SetNumberOfTuples(n);
    std::copy(array.values.begin(), array.values.end(), data->GetPointer(0));
    image->GetCellData()->AddArray(data);
  }
  if (!frame.hidden.empty()) {
    vtkNew<vtkUnsignedCharArray> ghost;
    ghost->SetName(vtkDataSetAttributes::GhostArrayName());
    ghost->SetNumberOfTuples(n);
    for (int c = 0; c < n; ++c) ghost->SetValue(c, frame.hidden[c] ? vtkDataSetAttributes::HIDDENCELL : 0);
    image->GetCellData()->AddArray(ghost);
  }
  if (frame.find("orientation_tensor")) image->GetCellData()->SetActiveTensors("orientation_tensor");
  if (frame.find("principal_direction")) image->GetCellData()->SetActiveVectors("principal_direction");
  write_xml<vtkXMLImageDataWriter>(path, image);
}

PvdSeries::PvdSeries(std::filesystem::path directory, std::string stem, std::string extension)
    : directory_(std::move(directory)), stem_(std::move(stem)), extension_(std::move(extension)) {
  std::filesystem::create_directories(directory_ / stem_);
}

void PvdSeries::resume(double time) {
  entries_.clear();
  if (std::filesystem::exists(pvd_path()))
    for (const auto& e : read_pvd(pvd_path()))
      if (e.time <= time * (1.0 + 1e-12)) entries_.push_back(e);
  write_pvd(pvd_path(), entries_);
}

std::string PvdSeries::next_file() const {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06zu.%s", stem_.c_str(), entries_.size(), extension_.c_str());
  return stem_ + "/" + name;
}

void PvdSeries::record(double time, const std::string& relative) {
  // A later frame at the same time (the last good state of an unstable run) replaces nothing.
  entries_.push_back({time, relative});
  write_pvd(pvd_path(), entries_);
}

void ParticleSeries::add(const ParticleFrame& frame) {
  const std::string relative = next_file();
  write_vtu(directory_ / relative, frame);
  record(frame.time, relative);
}

void FibreSeries::add(const FibreFrame& frame) {
  const std::string relative = next_file();
  write_vtp(directory_ / relative, frame);
  record(frame.time, relative);
}

void ImageSeries::add(const ImageFrame& frame) {
  const std::string relative = next_file();
  write_vti(directory_ / relative, frame);
  record(frame.time, relative);
}

}  // namespace fibresph::io
