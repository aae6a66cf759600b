#pragma once
// Offscreen pictures of a run (`fibresph render`): the mix as points coloured by a field with a
// colour bar and a time label, fibres as line segments, walls in grey and, as an option, the
// orientation field's principal directions. VTK renders through X: callers hold a PrivateXServer.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "io/vtk_writers.hpp"
#include "postproc/run_description.hpp"

namespace fibresph::postproc {

struct RenderOptions {
  std::string color_by = "velocity";  // velocity (magnitude), pressure, effective_viscosity, shear_rate
  int width = 1280, height = 720;
  bool orientation = false;           // draw the orientation field's principal directions
  // Colour range; min > max means the frame's own range.
  double range_min = 1.0, range_max = 0.0;
};

// The names --color-by accepts, and the unit of each (for the colour bar's title).
const std::vector<std::string>& colorable_fields();
std::string field_unit(const std::string& field);

// The value a particle shows when coloured by `field` (the magnitude for velocity).
double particle_value(const io::ParticleFrame& frame, const std::string& field, int index);

// The colour the map gives `value` over [min, max] (log10 scale with `log`), as 8-bit RGB.
std::array<unsigned char, 3> map_colour(double value, double min, double max, bool log = false);
// Fields drawn on a log scale (effective_viscosity, shear_rate).
bool log_scaled(const std::string& field);

// Renders frame `index` of the run (its particles, and the fibres and orientation field of the
// same time when the run has them) to a PNG, written atomically.
void render_frame(const RunDescription& run, std::size_t index, const RenderOptions& options,
                  const std::filesystem::path& png);

// The range of `field` over the mix in every particle frame (for one colour scale over --all).
std::array<double, 2> field_range(const RunDescription& run, const std::string& field);

}  // namespace fibresph::postproc
