#pragma once
// Where the fibres are and how they lie, as numbers an engineer can use:
//  - against the distance to the nearest mould wall or cut-out surface (the paper's finding that
//    fibres gather near walls and around the obstruction);
//  - across a section (cut line in 2D, plane in 3D): fibres crossing it per unit length (area) and
//    their mean |cos theta| to its normal, what a tensile-strength estimate takes in.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "postproc/fibre_set.hpp"
#include "postproc/mould_walls.hpp"

namespace fibresph::postproc {

struct DistanceBin {
  double from = 0.0, to = 0.0;  // distance to the nearest wall [m]
  double cavity_area = 0.0;     // of the mould(s) in this band [m^2], per unit depth in 2D (m^3 in 3D)
  double mix_area = 0.0;        // mix in the band: particles x r0^D
  int fibres = 0;               // fibre centres in the band
  double fibres_per_area = 0.0;        // fibres / mix_area [1/m^2, 1/m^3]; NaN without mix
  double fibre_volume_fraction = 0.0;  // steel / mix; NaN without mix
  double fibre_share = 0.0;            // of all fibres in the moulds
  double mix_share = 0.0;              // of all mix in the moulds
  Eigen::Vector3d orientation_factor = Eigen::Vector3d::Constant(0.0);  // <|p_k|>; NaN without fibres
  double wall_normal_factor = 0.0;     // <|p . n|>, n the nearest wall's normal: 0 = along the wall
};

struct WallDistanceStatistics {
  std::vector<DistanceBin> bins;
  int fibres_in_moulds = 0;
  double mix_in_moulds = 0.0;
  // Within `near_distance` (one fibre length unless said otherwise) of a wall: the fibres' share
  // and the mix's share there, the numbers behind "fibres gather near walls".
  double near_distance = 0.0;
  double near_fibre_share = 0.0, near_mix_share = 0.0;
  double near_area_share = 0.0;  // of the moulds' area (volume) there, full or not
};

// Fibres count by their centre; only fibres and mix inside a mould cavity count. `slice_length`
// is the y extent of a 3D casting slice (1 in 2D), so that areas become volumes.
WallDistanceStatistics wall_distance_statistics(const FibreSet& fibres, const MixSample& mix, const MouldWalls& walls,
                                                double bin_width, double near_distance, double slice_length = 1.0);

struct Section {
  std::string name;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
};

struct SectionCrossing {
  Section section;
  double size = 0.0;         // length (2D) or area (3D) of the section inside the mould cavities
  int fibres = 0;            // crossing it inside a cavity
  double per_size = 0.0;     // fibres / size [1/m, 1/m^2]
  double mean_cos = 0.0;     // <|p . n|> of the crossing fibres; NaN when none cross
};

// 3D sections are measured over the cavities' box [walls.lower(), walls.upper()] extended in y by
// `y_lower` .. `y_upper` (the slice).
SectionCrossing section_crossing(const FibreSet& fibres, const MouldWalls& walls, const Section& section,
                                 double y_lower = 0.0, double y_upper = 0.0);

// A section through each mould's middle: horizontal (normal along the vertical axis) and vertical
// (normal x).
std::vector<Section> default_sections(const geometry::Casting2D& casting, int dimension, double y_middle = 0.0);

}  // namespace fibresph::postproc
