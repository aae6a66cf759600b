#pragma once
// Structure-of-arrays particle store. Fluid particles come first ([0, fluid_count)), then the
// rigid boundary particles (wall layer and dummy layers), which never move.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/vec.hpp"

namespace fibresph {

enum class ParticleKind : std::uint8_t { fluid = 0, wall = 1, dummy = 2, fibre = 3, inclusion = 4 };

const char* to_string(ParticleKind kind);

// The kinds of the mix itself: fluid and fibre ends (a rigid inclusion's particles move with the
// mix but are its body, not mix).
inline bool is_mix(ParticleKind kind) { return kind == ParticleKind::fluid || kind == ParticleKind::fibre; }
// The kinds that move (the fluid particles, [0, fluid_count)): the mix and the inclusions.
inline bool moves(ParticleKind kind) { return is_mix(kind) || kind == ParticleKind::inclusion; }

// A steel fibre: two fluid-block particles (kind fibre) held a fibre length apart (sim/fibres.hpp).
struct FibrePair {
  int first = -1, second = -1;
  double length = 0.0;  // L0 [m]
};

// A rigid inclusion (sim/rigid_inclusions.hpp): its members are the fluid particles whose
// inclusion_id is its index.
struct RigidInclusion {
  double excess_density = 0.0;  // rho_s - rho_mix [kg/m^3]: the weight the predictor adds per member volume
};

template <int D>
struct ParticleSet {
  // Every particle.
  VecArray<D> position;
  VecArray<D> velocity;
  Eigen::VectorXd mass;
  Eigen::VectorXd density;  // constant in the projection method (paper eq. 9)
  Eigen::VectorXd pressure;
  std::vector<ParticleKind> kind;

  // Fluid particles only (size fluid_count); filled by the stepper.
  Eigen::VectorXd shear_rate;           // gd = sqrt(2 D:D)
  Eigen::VectorXd effective_viscosity;  // mu(gd)
  std::vector<std::uint8_t> free_surface;  // 0 interior, 1 open surface, 2 enclosed pocket (sim/enclosed_voids)
  Eigen::VectorXd surface_pressure;       // a free-surface particle's Dirichlet value (0 on the open surface)
  VecArray<D> pressure_gradient;  // grad p of the last projection, carried by the incremental scheme
  // The yield part of the stress, an exact-yield formulation's multiplier (sim/yield_formulation.hpp;
  // empty otherwise), warm-starting the next step.
  std::vector<Mat<D>> yield_stress;

  // Boundary particles only (indexed by particle index - fluid_count).
  VecArray<D> wall_normal;      // unit normal of the wall surface, pointing into the fluid
  Eigen::VectorXd wall_depth;   // distance of the particle behind the wall surface
  std::vector<int> wall_index;  // which wall of the scene the particle belongs to

  // Fibres (empty in a scene without them): the pairs, each particle's fibre (-1 for none, sized
  // fluid_count when there are fibres) and the penalty forces of the paper's constraint.
  std::vector<FibrePair> fibres;
  std::vector<int> fibre_id;
  VecArray<D> fibre_force;

  // Rigid inclusions (empty in a scene without them): each particle's inclusion (-1 for none,
  // sized fluid_count when there are inclusions) and its offset from the inclusion's centre of
  // mass in the body frame (its shape, as seeded).
  std::vector<RigidInclusion> inclusions;
  std::vector<int> inclusion_id;
  VecArray<D> inclusion_offset;

  int fluid_count = 0;

  int size() const { return static_cast<int>(kind.size()); }
  int boundary_count() const { return size() - fluid_count; }
  bool is_fluid(int i) const { return i < fluid_count; }

  // Allocates the per-fluid arrays once the particle counts are final.
  void finalise();
  // Takes out the boundary particles of one wall (a gate that opens); returns how many.
  int remove_wall_particles(int wall);
  // Takes out the fluid particles marked in `leaving` (sized fluid_count; mix that has left the
  // domain), and with a fibre end its whole fibre, with an inclusion's member its whole inclusion;
  // returns how many particles went.
  int remove_fluid_particles(std::vector<char> leaving);

 private:
  // Drops the inclusions left without members and numbers the others in order.
  void renumber_inclusions();
};

// The field table: every array of a particle set once, with which particles it covers and what a
// step does to it, in the order of a checkpoint (io/checkpoint.cpp). Checkpoints, the removal of
// particles (ParticleSet::remove_*), the state a guard's retry restores (sim/simulation.cpp) and
// the point arrays of the frames (io/particle_frame.cpp) go through it, so a new array is one line
// here besides its member.
enum class FieldExtent {
  every_particle,  // one entry per particle, fluid first
  fluid,           // one per fluid particle ([0, fluid_count))
  boundary,        // one per boundary particle (index - fluid_count)
  list,            // not per particle (the fibres, the inclusions)
};

struct FieldInfo {
  const char* name;
  FieldExtent extent;
  bool stepped;  // a step changes it (a retry restores it)
  bool scratch;  // a step recomputes it before it is read (no checkpoint keeps it)
  bool frame;    // a point array of the particles' frames (io/particle_frame.cpp), when not empty
};

// Calls visit(info, set.array...) for every array of the sets, in table order: one set to read or
// write its arrays, two to copy between them.
template <class Visit, class... Sets>
void for_each_field(Visit&& visit, Sets&... sets) {
  using E = FieldExtent;
  visit(FieldInfo{"position", E::every_particle, true, false, false}, sets.position...);
  visit(FieldInfo{"velocity", E::every_particle, true, false, true}, sets.velocity...);
  visit(FieldInfo{"mass", E::every_particle, false, false, false}, sets.mass...);
  visit(FieldInfo{"density", E::every_particle, false, false, false}, sets.density...);
  visit(FieldInfo{"pressure", E::every_particle, true, false, true}, sets.pressure...);
  visit(FieldInfo{"kind", E::every_particle, false, false, true}, sets.kind...);
  visit(FieldInfo{"shear_rate", E::fluid, true, false, true}, sets.shear_rate...);
  visit(FieldInfo{"effective_viscosity", E::fluid, true, false, true}, sets.effective_viscosity...);
  visit(FieldInfo{"free_surface", E::fluid, true, false, true}, sets.free_surface...);
  visit(FieldInfo{"surface_pressure", E::fluid, false, true, false}, sets.surface_pressure...);
  visit(FieldInfo{"pressure_gradient", E::fluid, true, false, false}, sets.pressure_gradient...);
  visit(FieldInfo{"yield_stress", E::fluid, true, false, false}, sets.yield_stress...);
  visit(FieldInfo{"wall_normal", E::boundary, false, false, false}, sets.wall_normal...);
  visit(FieldInfo{"wall_depth", E::boundary, false, false, false}, sets.wall_depth...);
  visit(FieldInfo{"wall_index", E::boundary, false, false, false}, sets.wall_index...);
  visit(FieldInfo{"fibres", E::list, false, false, false}, sets.fibres...);
  visit(FieldInfo{"fibre_id", E::fluid, false, false, true}, sets.fibre_id...);
  visit(FieldInfo{"fibre_force", E::fluid, true, false, false}, sets.fibre_force...);
  visit(FieldInfo{"inclusions", E::list, false, false, false}, sets.inclusions...);
  visit(FieldInfo{"inclusion_id", E::fluid, false, false, true}, sets.inclusion_id...);
  visit(FieldInfo{"inclusion_offset", E::fluid, false, false, false}, sets.inclusion_offset...);
}

}  // namespace fibresph
