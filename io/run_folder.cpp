#include "io/run_folder.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace fibresph::io {

namespace fs = std::filesystem;

namespace {
void require_file(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw RunFolderError("'" + path.string() + "': no such file");
}

template <class Reader>
auto read_xml(const fs::path& path) {
  require_file(path);
  vtkNew<Reader> reader;
  if (!reader->CanReadFile(path.c_str())) throw RunFolderError("'" + path.string() + "': not a readable VTK XML file");
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0) throw RunFolderError("'" + path.string() + "': VTK could not read it");
  vtkSmartPointer<std::remove_pointer_t<decltype(reader->GetOutput())>> data = reader->GetOutput();
  return data;
}

std::vector<PointArray> arrays_of(vtkDataSetAttributes* attributes, vtkIdType tuples) {
  std::vector<PointArray> arrays;
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i) {
    vtkDataArray* data = attributes->GetArray(i);
    if (!data || !data->GetName() || std::string(data->GetName()) == vtkDataSetAttributes::GhostArrayName()) continue;
    PointArray a{data->GetName(), data->GetNumberOfComponents(), {}};
    a.values.resize(static_cast<std::size_t>(tuples) * a.components);
    for (vtkIdType t = 0; t < tuples; ++t)
      for (int c = 0; c < a.components; ++c) a.values[t * a.components + c] = data->GetComponent(t, c);
    arrays.push_back(std::move(a));
  }
  return arrays;
}
}  // namespace

std::vector<PvdEntry> read_pvd(const fs::path& path) {
  require_file(path);
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  if (!parser->Parse()) throw RunFolderError("'" + path.string() + "': not valid XML");
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root || std::string(root->GetName()) != "VTKFile" || !root->GetAttribute("type") ||
      std::string(root->GetAttribute("type")) != "Collection")
    throw RunFolderError("'" + path.string() + "': not a VTK collection (.pvd)");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection) throw RunFolderError("'" + path.string() + "': no <Collection> element");
  std::vector<PvdEntry> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* set = collection->GetNestedElement(i);
    double time = 0.0;
    const char* file = set->GetAttribute("file");
    if (std::string(set->GetName()) != "DataSet" || !file || !set->GetScalarAttribute("timestep", time))
      throw RunFolderError("'" + path.string() + "': DataSet " + std::to_string(i) + " lacks a file or a timestep");
    entries.push_back({time, file});
  }
  return entries;
}

ParticleFrame read_vtu(const fs::path& path) {
  auto grid = read_xml<vtkXMLUnstructuredGridReader>(path);
  ParticleFrame frame;
  frame.points = static_cast<int>(grid->GetNumberOfPoints());
  frame.positions.resize(3 * frame.points);
  for (vtkIdType i = 0; i < frame.points; ++i) grid->GetPoint(i, &frame.positions[3 * i]);
  frame.arrays = arrays_of(grid->GetPointData(), frame.points);
  return frame;
}

FibreFrame read_vtp(const fs::path& path) {
  auto poly = read_xml<vtkXMLPolyDataReader>(path);
  FibreFrame frame;
  frame.fibres = static_cast<int>(poly->GetNumberOfLines());
  if (poly->GetNumberOfPoints() != 2 * frame.fibres)
    throw RunFolderError("'" + path.string() + "': expected two points per fibre line");
  frame.ends.resize(6 * frame.fibres);
  for (vtkIdType i = 0; i < 2 * frame.fibres; ++i) poly->GetPoint(i, &frame.ends[3 * i]);
  frame.cell_arrays = arrays_of(poly->GetCellData(), frame.fibres);
  return frame;
}

ImageFrame read_vti(const fs::path& path) {
  auto image = read_xml<vtkXMLImageDataReader>(path);
  ImageFrame frame;
  int extent[6];
  image->GetExtent(extent);
  frame.dimension = extent[5] > extent[4] ? 3 : 2;
  frame.cells = {extent[1] - extent[0], extent[3] - extent[2], std::max(1, extent[5] - extent[4])};
  image->GetOrigin(frame.origin.data());
  frame.spacing = image->GetSpacing()[0];
  const vtkIdType n = image->GetNumberOfCells();
  frame.cell_arrays = arrays_of(image->GetCellData(), n);
  if (auto* ghost = vtkUnsignedCharArray::SafeDownCast(image->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()))) {
    frame.hidden.resize(n);
    for (vtkIdType c = 0; c < n; ++c) frame.hidden[c] = (ghost->GetValue(c) & vtkDataSetAttributes::HIDDENCELL) ? 1 : 0;
  }
  return frame;
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::values(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw RunFolderError("CSV has no column '" + name + "'");
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& row : rows) v.push_back(row[c]);
  return v;
}

CsvTable read_csv(const fs::path& path) {
  require_file(path);
  std::ifstream in(path);
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) throw RunFolderError("'" + path.string() + "': empty");
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) table.columns.push_back(name);
  }
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      try {
        row.push_back(cell.empty() ? std::nan("") : std::stod(cell));
      } catch (const std::exception&) {
        throw RunFolderError("'" + path.string() + "' line " + std::to_string(number) + ": '" + cell + "' is not a number");
      }
    }
    // A run killed mid-write leaves at most a short last row: skip it rather than fail.
    if (row.size() != table.columns.size()) {
      if (in.peek() == EOF) break;
      throw RunFolderError("'" + path.string() + "' line " + std::to_string(number) + ": " + std::to_string(row.size()) +
                           " values for " + std::to_string(table.columns.size()) + " columns");
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace fibresph::io
