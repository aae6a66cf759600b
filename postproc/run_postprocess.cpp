#include "postproc/run_postprocess.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/run_folder.hpp"
#include "io/vtk_writers.hpp"
#include "postproc/mould_walls.hpp"

namespace fibresph::postproc {

namespace fs = std::filesystem;

namespace {
std::string number(double x) {
  if (std::isnan(x)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

std::string join(const std::vector<double>& values) {
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += (i ? "," : "") + number(values[i]);
  return line + "\n";
}

// The series' frames, read back; an empty list when the run wrote none.
std::vector<io::PvdEntry> series(const fs::path& pvd) {
  return fs::exists(pvd) ? io::read_pvd(pvd) : std::vector<io::PvdEntry>{};
}

std::vector<FillSample> fill_samples(const io::CsvTable& metrics) {
  std::vector<FillSample> samples;
  if (metrics.column("mould_fill_fraction") < 0) return samples;
  const auto t = metrics.values("time"), f = metrics.values("mould_fill_fraction"),
             level = metrics.values("mould_fill_level"), hopper = metrics.values("hopper_mass"),
             front = metrics.values("front_y");
  for (std::size_t i = 0; i < t.size(); ++i) samples.push_back({t[i], f[i], level[i], hopper[i], front[i]});
  return samples;
}
}  // namespace

FibreSnapshot fibre_snapshot(const FibreSet& fibres, const MixSample& mix, const MouldWalls& walls, double time,
                             double slice_length) {
  FibreSnapshot s;
  s.time = time;
  if (walls.empty()) {
    std::vector<Eigen::Vector3d> directions;
    for (int i = 0; i < fibres.size(); ++i) directions.push_back(fibres.direction(i));
    s.fibres_in_moulds = fibres.size();
    s.orientation_factor = orientation_statistics(fibres.dimension, directions).orientation_factor;
    s.near_fibre_share = s.near_mix_share = s.near_area_share = std::nan("");
    return s;
  }
  // One bin as wide as the fibre length is enough for the shares near walls.
  const auto w = wall_distance_statistics(fibres, mix, walls, fibres.length, fibres.length, slice_length);
  s.fibres_in_moulds = w.fibres_in_moulds;
  s.near_fibre_share = w.near_fibre_share;
  s.near_mix_share = w.near_mix_share;
  s.near_area_share = w.near_area_share;
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i < fibres.size(); ++i)
    if (walls.in_cavity(fibres.centre(i))) directions.push_back(fibres.direction(i));
  s.orientation_factor = directions.empty() ? Eigen::Vector3d::Constant(std::nan(""))
                                            : orientation_statistics(fibres.dimension, directions).orientation_factor;
  return s;
}

namespace {

const char* const axes[] = {"x", "y", "z"};

// Fibre frames pair with the particle frame of the same time: each gives a fibre snapshot, the
// section crossings, and (write_orientation) a frame of the orientation series. Returns the
// last frame's fibres and mix.
std::pair<FibreSet, MixSample> read_fibre_frames(const RunDescription& run, const std::vector<io::PvdEntry>& particles,
                                                 const std::vector<io::PvdEntry>& fibres, const MouldWalls& walls,
                                                 bool write_orientation, PostprocessSummary& out) {
  const fs::path& dir = run.dir;
  const GridSpec grid = run.orientation_grid();
  std::unique_ptr<io::ImageSeries> images;
  if (write_orientation) {
    if (fs::exists(dir / "orientation")) fs::remove_all(dir / "orientation");
    images = std::make_unique<io::ImageSeries>(dir, "orientation");
  }
  FibreSet last_fibres;
  MixSample last_mix;
  std::size_t p = 0;
  for (const auto& entry : fibres) {
    while (p + 1 < particles.size() && particles[p].time < entry.time - 1e-12) ++p;
    const auto fibre_frame = io::read_vtp(dir / entry.file);
    const auto set = fibre_set(fibre_frame, run);
    const auto mix = mix_sample(io::read_vtu(dir / particles[p].file), run);
    if (images) images->add(orientation_image(orientation_field(set, mix, grid), entry.time));
    auto snapshot = fibre_snapshot(set, mix, walls, entry.time, run.slice_length());
    if (const auto* error = fibre_frame.find("length_error"))
      for (double e : error->values) snapshot.max_length_error = std::max(snapshot.max_length_error, std::abs(e));
    out.fibre_history.push_back(snapshot);
    if (!walls.empty()) {
      std::vector<SectionCrossing> crossings;
      for (const auto& section : run.sections)
        crossings.push_back(section_crossing(set, walls, section, run.domain_lower[1], run.domain_upper[1]));
      out.sections.push_back(std::move(crossings));
      out.section_times.push_back(entry.time);
    }
    last_fibres = set;
    last_mix = mix;
  }
  if (images) out.written.push_back("orientation.pvd");
  return {last_fibres, last_mix};
}

void write_fibre_history(const RunDescription& run, PostprocessSummary& out) {
  std::ostringstream history;
  history << "time,fibres_in_moulds,near_wall_fibre_share,near_wall_mix_share,near_wall_area_share";
  for (int k = 0; k < run.dimension; ++k) history << ",orientation_factor_" << axes[k];
  history << ",max_length_error\n";
  for (const auto& s : out.fibre_history) {
    std::vector<double> row{s.time, static_cast<double>(s.fibres_in_moulds), s.near_fibre_share, s.near_mix_share, s.near_area_share};
    for (int k = 0; k < run.dimension; ++k) row.push_back(s.orientation_factor[k]);
    row.push_back(s.max_length_error);
    history << join(row);
  }
  io::write_text_atomically(run.dir / "fibre_history.csv", history.str());
  out.written.push_back("fibre_history.csv");
}

// The last frame's fibres by distance from the mould walls (bins of run.distance_bin).
void write_wall_distance(const RunDescription& run, const FibreSet& fibres, const MixSample& mix, const MouldWalls& walls,
                         PostprocessSummary& out) {
  out.final_wall_distance = wall_distance_statistics(fibres, mix, walls, run.distance_bin, run.fibre_length, run.slice_length());
  std::ostringstream csv;
  csv << "distance_from,distance_to,cavity_area,mix_area,fibres,fibres_per_area,fibre_volume_fraction,fibre_share,mix_share";
  for (int k = 0; k < run.dimension; ++k) csv << ",orientation_factor_" << axes[k];
  csv << ",wall_normal_factor\n";
  for (const auto& b : out.final_wall_distance.bins) {
    std::vector<double> row{b.from,      b.to,          b.cavity_area,           b.mix_area,   static_cast<double>(b.fibres),
                            b.fibres_per_area, b.fibre_volume_fraction, b.fibre_share, b.mix_share};
    for (int k = 0; k < run.dimension; ++k) row.push_back(b.orientation_factor[k]);
    row.push_back(b.wall_normal_factor);
    csv << join(row);
  }
  io::write_text_atomically(run.dir / "wall_distance.csv", csv.str());
  out.written.push_back("wall_distance.csv");
}

void write_sections(const RunDescription& run, PostprocessSummary& out) {
  std::ostringstream sections;
  sections << "time,section,point_x,point_y,point_z,normal_x,normal_y,normal_z,size,fibres,fibres_per_size,mean_abs_cos\n";
  for (std::size_t t = 0; t < out.sections.size(); ++t)
    for (const auto& c : out.sections[t]) {
      sections << number(out.section_times[t]) << "," << c.section.name;
      std::vector<double> row{c.section.point[0],  c.section.point[1],  c.section.point[2], c.section.normal[0],
                              c.section.normal[1], c.section.normal[2], c.size,             static_cast<double>(c.fibres),
                              c.per_size,          c.mean_cos};
      sections << "," << join(row);
    }
  io::write_text_atomically(run.dir / "sections.csv", sections.str());
  out.written.push_back("sections.csv");
}

// fill.csv from metrics.csv: at most about 1000 rows (metrics.csv has one per step), the last
// always.
void write_fill(const RunDescription& run, PostprocessSummary& out) {
  if (!fs::exists(run.dir / "metrics.csv")) return;
  out.fill = fill_samples(io::read_csv(run.dir / "metrics.csv"));
  if (out.fill.empty()) return;
  out.fill_summary = summarise_fill(out.fill, run.full_fraction);
  std::ostringstream csv;
  csv << "time,mould_fill_fraction,mould_fill_level,hopper_mass,front_y\n";
  const double spacing = out.fill.back().time / 1000.0;
  double next = -1.0;
  for (std::size_t i = 0; i < out.fill.size(); ++i) {
    const auto& f = out.fill[i];
    if (f.time < next && i + 1 < out.fill.size()) continue;
    next = f.time + spacing;
    csv << join({f.time, f.fill_fraction, f.fill_level, f.hopper_mass, f.front_y});
  }
  io::write_text_atomically(run.dir / "fill.csv", csv.str());
  out.written.push_back("fill.csv");
}

}  // namespace

PostprocessSummary postprocess_run(const RunDescription& run, bool write_orientation) {
  PostprocessSummary out;
  const MouldWalls walls(run.casting, run.dimension);
  const auto particles = series(run.dir / "particles.pvd");
  const auto fibres = run.fibres ? series(run.dir / "fibres.pvd") : std::vector<io::PvdEntry>{};
  if (particles.empty()) throw io::RunFolderError("'" + run.dir.string() + "' has no particles.pvd frames: nothing to post-process");
  out.frames = static_cast<int>(particles.size());
  if (!fibres.empty()) {
    const auto [last_fibres, last_mix] = read_fibre_frames(run, particles, fibres, walls, write_orientation, out);
    write_fibre_history(run, out);
    if (!walls.empty()) {
      write_wall_distance(run, last_fibres, last_mix, walls, out);
      write_sections(run, out);
    }
  }
  write_fill(run, out);
  return out;
}

}  // namespace fibresph::postproc
