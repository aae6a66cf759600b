#include "postproc/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "io/run_folder.hpp"
#include "postproc/window_png.hpp"

namespace fibresph::postproc {

namespace fs = std::filesystem;

namespace {
vtkSmartPointer<vtkLookupTable> make_lut(double min, double max, bool log) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
  lut->SetNumberOfTableValues(256);
  if (log) lut->SetScaleToLog10();
  lut->SetTableRange(min, max > min ? max : min * (1.0 + 1e-12) + 1e-12);
  lut->Build();
  return lut;
}

// The frame of `entries` at `time`, or none.
const io::PvdEntry* at_time(const std::vector<io::PvdEntry>& entries, double time) {
  for (const auto& e : entries)
    if (std::abs(e.time - time) <= 1e-9 * std::max(1.0, std::abs(time))) return &e;
  return nullptr;
}

vtkSmartPointer<vtkPolyData> point_cloud(const std::vector<std::array<double, 3>>& points, const std::vector<double>* values) {
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  for (const auto& x : points) {
    const vtkIdType id = p->InsertNextPoint(x.data());
    verts->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(p);
  poly->SetVerts(verts);
  if (values) {
    vtkNew<vtkDoubleArray> s;
    s->SetName("value");
    s->SetNumberOfTuples(static_cast<vtkIdType>(values->size()));
    std::copy(values->begin(), values->end(), s->GetPointer(0));
    poly->GetPointData()->SetScalars(s);
  }
  return poly;
}

vtkSmartPointer<vtkActor> actor_of(vtkPolyData* poly) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  // Flat colours: what the map says is what the picture shows (no shading on points).
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkActor> segments_actor(const std::vector<std::array<double, 6>>& segments, double r, double g, double b,
                                         double width) {
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (const auto& s : segments) {
    const vtkIdType ids[2] = {p->InsertNextPoint(s[0], s[1], s[2]), p->InsertNextPoint(s[3], s[4], s[5])};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(p);
  poly->SetLines(lines);
  auto actor = actor_of(poly);
  actor->GetMapper()->ScalarVisibilityOff();
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  return actor;
}
}  // namespace

const std::vector<std::string>& colorable_fields() {
  static const std::vector<std::string> fields{"velocity", "pressure", "effective_viscosity", "shear_rate"};
  return fields;
}

std::string field_unit(const std::string& field) {
  if (field == "velocity") return "m/s";
  if (field == "pressure") return "Pa";
  if (field == "effective_viscosity") return "Pa s";
  if (field == "shear_rate") return "1/s";
  return "";
}

double particle_value(const io::ParticleFrame& frame, const std::string& field, int index) {
  const io::PointArray* a = frame.find(field);
  if (!a) throw io::RunFolderError("the particle frame has no array '" + field + "'");
  if (a->components == 1) return a->values[index];
  double sum = 0.0;
  for (int c = 0; c < a->components; ++c) sum += a->values[a->components * index + c] * a->values[a->components * index + c];
  return std::sqrt(sum);
}

bool log_scaled(const std::string& field) { return field == "effective_viscosity" || field == "shear_rate"; }

std::array<unsigned char, 3> map_colour(double value, double min, double max, bool log) {
  auto lut = make_lut(min, max, log);
  double rgb[3];
  lut->GetColor(value, rgb);
  return {static_cast<unsigned char>(std::lround(255 * rgb[0])), static_cast<unsigned char>(std::lround(255 * rgb[1])),
          static_cast<unsigned char>(std::lround(255 * rgb[2]))};
}

std::array<double, 2> field_range(const RunDescription& run, const std::string& field) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& entry : io::read_pvd(run.dir / "particles.pvd")) {
    const auto frame = io::read_vtu(run.dir / entry.file);
    const io::PointArray* kind = frame.find("kind");
    for (int i = 0; i < frame.points; ++i) {
      const int k = kind ? static_cast<int>(kind->values[i]) : 0;
      if (k != 0 && k != 3) continue;
      const double v = particle_value(frame, field, i);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return {lo, hi};
}

void render_frame(const RunDescription& run, std::size_t index, const RenderOptions& options, const fs::path& png) {
  const auto particles = io::read_pvd(run.dir / "particles.pvd");
  if (index >= particles.size())
    throw io::RunFolderError("'" + (run.dir / "particles.pvd").string() + "' has " + std::to_string(particles.size()) +
                             " frames, no frame " + std::to_string(index));
  const auto& entry = particles[index];
  const auto frame = io::read_vtu(run.dir / entry.file);
  const io::PointArray* kind = frame.find("kind");

  std::vector<std::array<double, 3>> mix, walls;
  std::vector<double> values;
  double lower[3] = {1e300, 1e300, 1e300}, upper[3] = {-1e300, -1e300, -1e300};
  for (int i = 0; i < frame.points; ++i) {
    const std::array<double, 3> x{frame.positions[3 * i], frame.positions[3 * i + 1], frame.positions[3 * i + 2]};
    for (int k = 0; k < 3; ++k) {
      lower[k] = std::min(lower[k], x[k]);
      upper[k] = std::max(upper[k], x[k]);
    }
    const int k = kind ? static_cast<int>(kind->values[i]) : 0;
    if (k == 0 || k == 3) {
      mix.push_back(x);
      values.push_back(particle_value(frame, options.color_by, i));
    } else {
      walls.push_back(x);
    }
  }
  double min = options.range_min, max = options.range_max;
  if (min > max) {
    min = values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
    max = values.empty() ? 1.0 : *std::max_element(values.begin(), values.end());
  }
  // Viscosity spans eta to eta + m tau0 (six orders of magnitude and more), the shear rate
  // likewise: a log scale, floored six decades below the top.
  const bool log = log_scaled(options.color_by) && max > 0.0;
  if (log) min = std::max(min, 1e-6 * max);
  auto lut = make_lut(min, max, log);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);

  // Camera: 2D straight on, fitted to the particles; 3D from above at an angle.
  const double aspect = static_cast<double>(options.width) / options.height;
  double pixels_per_metre = 1.0;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double centre[3] = {0.5 * (lower[0] + upper[0]), 0.5 * (lower[1] + upper[1]), 0.5 * (lower[2] + upper[2])};
  if (run.dimension == 2) {
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0], centre[1], centre[2] + 1.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    // Room on the right for the colour bar.
    const double half = 1.04 * std::max(0.5 * (upper[1] - lower[1]), 0.5 * (upper[0] - lower[0]) / (0.82 * aspect));
    camera->SetParallelScale(half);
    pixels_per_metre = options.height / (2.0 * half);
    camera->SetFocalPoint(centre[0] + 0.08 * aspect * half, centre[1], centre[2]);
    camera->SetPosition(centre[0] + 0.08 * aspect * half, centre[1], centre[2] + 1.0);
  }

  auto mix_poly = point_cloud(mix, &values);
  auto mix_actor = actor_of(mix_poly);
  mix_actor->GetMapper()->SetLookupTable(lut);
  mix_actor->GetMapper()->SetScalarRange(min, max);
  mix_actor->GetMapper()->ScalarVisibilityOn();
  auto wall_actor = actor_of(point_cloud(walls, nullptr));
  wall_actor->GetMapper()->ScalarVisibilityOff();
  wall_actor->GetProperty()->SetColor(0.62, 0.62, 0.62);
  renderer->AddActor(wall_actor);
  renderer->AddActor(mix_actor);

  // Fibres and the orientation field of the same time.
  std::vector<std::array<double, 6>> fibre_segments, field_segments;
  const auto fibre_frames = fs::exists(run.dir / "fibres.pvd") ? io::read_pvd(run.dir / "fibres.pvd") : std::vector<io::PvdEntry>{};
  const auto field_frames = options.orientation && fs::exists(run.dir / "orientation.pvd")
                                ? io::read_pvd(run.dir / "orientation.pvd")
                                : std::vector<io::PvdEntry>{};
  if (const auto* f = at_time(fibre_frames, entry.time)) {
      const auto fibres = io::read_vtp(run.dir / f->file);
      for (int i = 0; i < fibres.fibres; ++i)
        fibre_segments.push_back({fibres.ends[6 * i], fibres.ends[6 * i + 1], fibres.ends[6 * i + 2] + 1e-6,
                                  fibres.ends[6 * i + 3], fibres.ends[6 * i + 4], fibres.ends[6 * i + 5] + 1e-6});
    }
  if (const auto* o = at_time(field_frames, entry.time)) {
      const auto image = io::read_vti(run.dir / o->file);
      const auto* count = image.find("fibre_count");
      const auto* direction = image.find("principal_direction");
      const auto* anisotropy = image.find("anisotropy");
      for (int c = 0; count && direction && anisotropy && c < image.cell_count(); ++c) {
        if (count->values[c] <= 0.0) continue;
        const int i = c % image.cells[0], j = (c / image.cells[0]) % image.cells[1], k = c / (image.cells[0] * image.cells[1]);
        const double mid[3] = {image.origin[0] + (i + 0.5) * image.spacing, image.origin[1] + (j + 0.5) * image.spacing,
                               image.dimension == 3 ? image.origin[2] + (k + 0.5) * image.spacing : 2e-6};
        const double half = 0.45 * image.spacing * std::max(0.15, anisotropy->values[c]);
        const double* d = &direction->values[3 * c];
        field_segments.push_back({mid[0] - half * d[0], mid[1] - half * d[1], mid[2] - half * d[2], mid[0] + half * d[0],
                                  mid[1] + half * d[1], mid[2] + half * d[2]});
      }
    }
  const double point_size = run.dimension == 2 ? std::max(1.0, 0.9 * run.r0 * pixels_per_metre) : 4.0;
  mix_actor->GetProperty()->SetPointSize(point_size);
  wall_actor->GetProperty()->SetPointSize(point_size);
  if (run.dimension == 3) {
    mix_actor->GetProperty()->RenderPointsAsSpheresOn();
    mix_actor->GetProperty()->LightingOn();
  }
  // With the orientation field the fibres step back (light grey) behind its principal directions.
  if (!fibre_segments.empty())
    renderer->AddActor(options.orientation ? segments_actor(fibre_segments, 0.55, 0.55, 0.55, 1.5)
                                           : segments_actor(fibre_segments, 0.05, 0.05, 0.05, 2.5));
  if (!field_segments.empty()) renderer->AddActor(segments_actor(field_segments, 0.45, 0.0, 0.45, 5.0));

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle((options.color_by + " [" + field_unit(options.color_by) + "]" + (log ? ", log" : "")).c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-#6.3g");
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.86, 0.1);
  bar->SetWidth(0.1);
  bar->SetHeight(0.8);
  for (vtkTextProperty* t : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    t->SetColor(0.0, 0.0, 0.0);
    t->ShadowOff();
    t->ItalicOff();
  }
  renderer->AddActor2D(bar);

  char label[160];
  std::snprintf(label, sizeof label, "%s   t = %.3f s", run.scene.name.c_str(), entry.time);
  vtkNew<vtkTextActor> text;
  text->SetInput(label);
  text->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  text->GetTextProperty()->SetFontSize(std::max(12, options.height / 36));
  text->SetDisplayPosition(12, options.height - 12 - std::max(12, options.height / 36));
  renderer->AddActor2D(text);

  if (run.dimension == 3) {
    // z is up in a 3D scene: look at the x-z face from the front (-y), a little from the side and
    // from above.
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + 0.35, centre[1] - 1.0, centre[2] + 0.45);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    camera->Zoom(1.15);
    renderer->ResetCameraClippingRange();
  }
  save_window_png(window, png);
}

}  // namespace fibresph::postproc
