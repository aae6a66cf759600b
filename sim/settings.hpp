#pragma once
// Everything the solver needs to know about a scene, as plain values. io/scene fills it from the
// scene file; sim/ never reads files.
#include <limits>
#include <string>
#include <vector>

#include "sim/domain.hpp"
#include "sim/fibres.hpp"
#include "sim/kernel.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/registry.hpp"
#include "sim/rheology.hpp"
#include "sim/vec.hpp"
#include "sim/wall_condition.hpp"

namespace fibresph {

// automatic: explicit in a step where eq. 12's viscous limit does not bound dt (water), implicit
// where it would (a stiff Bingham mix), so no step pays for a solve it does not need.
enum class ViscosityScheme { implicit, explicit_, automatic };
// The schemes by name (viscosity.scheme), each with its part of docs/scene-format.md.
const std::vector<StepsEntry<ViscosityScheme>>& viscosity_schemes();
ViscosityScheme viscosity_scheme_from_name(const std::string& name);
const char* to_string(ViscosityScheme scheme);

// The speed V of eq. 12's CFL bound (sim/flow_speeds.hpp). relative: a particle's largest speed
// relative to its neighbours within the support (to a wall: along its normal), and its own up to
// the viscous speed mu / (rho r0); absolute: the paper's, each particle's own speed.
enum class CflSpeed { relative, absolute };
const std::vector<StepsEntry<CflSpeed>>& cfl_speeds();  // by name (time.cfl_speed)
CflSpeed cfl_speed_from_name(const std::string& name);
const char* to_string(CflSpeed speed);

// The pressure gradient of the corrector (paper eq. 10).
// symmetric: grad p_a = sum_b V_b (p_a + p_b) grad_a W_ab (Cummins & Rudman 1999, the form of the
//   paper's ISPH): pair forces equal and opposite, so a positive pressure only ever pushes
//   particles apart, also where the support is truncated (splashes, thin sheets, wall impact).
// corrected: grad p_a = L_a sum_b V_b (p_b - p_a) grad_a W_ab, exact for linear fields, but not
//   conservative: in a sheet a few particles thick it can point a particle into a wall.
//   A mix at rest needs the exact form: the symmetric form's error balances gravity only in a
//   packing compressed with depth, so a heap keeps creeping (docs/validation.md, "Arrest and volume").
//   With the full pressure, negative pressure counts as zero between fluid particles where the
//   mix has a free surface, as in the symmetric form; wall ghosts stay linear.
enum class PressureGradient { symmetric, corrected, adaptive };
// The forms by name (pressure.gradient), each with its part of docs/scene-format.md.
const std::vector<StepsEntry<PressureGradient>>& pressure_gradients();
PressureGradient pressure_gradient_from_name(const std::string& name);
const char* to_string(PressureGradient form);

// How the pressure enters the step (paper eqs. 5, 9, 10; docs/validation.md, "Arrest and volume").
// plain: the paper's scheme, the predictor (eq. 5) without pressure and the PPE for p_n+1.
// carried: the predictor carries -grad p_n / rho, the corrector's own gradient of the last step,
//   and the PPE projects the velocity without it, u* + dt / rho grad p_n, for the whole p_n+1
//   (the standard incremental scheme of Guermond, Minev & Shen 2006 written for the total
//   pressure). The rheology and the viscous solve see a mix at rest in equilibrium inside the
//   step; an inviscid fluid gets exactly the plain scheme's projection, hence its stability in
//   violent flow.
// incremental: the PPE solves for p_n+1 - p_n with the kernel-corrected gradient accumulated
//   into grad p_n: exact at rest, unstable in violent free-surface flow.

struct LinearSolverSettings {
  std::string method = "cg_ichol";  // one of linear_solver_names()
  double tolerance = 1e-8;          // relative residual |Ax - b| / |b|
  int max_iterations = 1000;
  // Unknowns per particle: 1 for the PPE, D for the viscous system (velocity components,
  // interleaved). Set by the system's owner, not a scene key; amg_pcg tunes its hierarchy by it.
  int unknowns_per_particle = 1;
};

template <int D>
struct WallSettings {
  std::string name;
  std::string condition = "no_slip";  // a registered wall condition (sim/wall_condition.hpp)
  Vec<D> velocity = Vec<D>::Zero();    // tangential motion of a rigid wall (a lid, a belt) [m/s]
  WallSlip slip;                       // the condition's rule, wall_slip(condition, its keys)
  // A gate: its particles are taken out at this time, opening what it closed [s].
  double removed_at = std::numeric_limits<double>::infinity();
};

template <int D>
struct SimulationSettings {
  Domain<D> domain;
  Vec<D> gravity = Vec<D>::Zero();  // body force per unit mass [m/s^2]
  double r0 = 0.01;                 // initial particle spacing [m]

  KernelType kernel = KernelType::wendland_c2;
  double h_over_r0 = 1.3;
  bool gradient_correction = true;

  double density = 1000.0;  // [kg/m^3]
  Rheology rheology;

  ViscosityScheme viscosity_scheme = ViscosityScheme::automatic;
  LinearSolverSettings viscosity_solver{"amg_pcg", 1e-6, 1000};
  int picard_iterations = 5;  // 1 = viscosity lagged from the previous step
  double picard_tolerance = 1e-3;
  std::string pair_mean = "pair_strain";  // a registered pair mean (sim/pair_mean.hpp)
  // Weight w of the stress (mixed) form of the viscous term, blended into Morris's operator by a
  // deferred correction inside the Picard sweeps (viscosity.hpp); 0 = Morris's operator alone.
  double stress_form_weight = 0.8;
  // How the yield stress enters the step (sim/yield_formulation.hpp): "regularised" (the law's
  // viscosity) or an exact-yield formulation, with the parameters the formulations declare
  // (viscosity.<name>; a formulation's default where a name is missing).
  std::string yield_formulation = "regularised";
  OptionValues yield_parameters;

  LinearSolverSettings pressure_solver{"amg_pcg", 1e-8, 2000};  // its tolerance: a calm step's
  double pressure_flow_tolerance = 1e-4;  // the PPE's relative residual in flow (rms speed >= calm_speed)
  std::string pressure_scheme = "plain";  // a registered scheme (sim/pressure_scheme.hpp)
  PressureSchemeSteps pressure_steps;      // what that scheme does in a step (its entry's)
  PressureGradient pressure_gradient = PressureGradient::symmetric;
  // Relaxation time of the density-invariance source of the PPE (sim/volume_correction.hpp) [s];
  // 0 = off.
  double volume_relaxation = 0.0;
  // pressure.gradient = adaptive: the corrected form while the mix's rms speed is below this, the
  // symmetric one from three times it [m/s].
  double calm_speed = 0.01;
  bool clamp_tension = true;  // symmetric gradient: p < 0 counts as 0 where there is a free surface
  // Deferred correction that makes the PPE Laplacian exact for linear pressure fields where the
  // support is truncated (free surface): sweeps of the same SPD matrix, see pressure.hpp.
  bool laplacian_correction = true;
  // The sweeps run only in a step whose mix has a free surface and an rms speed below this (a
  // free surface at rest); 0 = in every step.
  double laplacian_correction_speed = 0.01;
  int laplacian_sweeps = 20;
  double laplacian_tolerance = 1e-6;  // relative change of p between sweeps
  double max_speed = 0.0;  // a fluid particle faster than this ends the run as unstable; 0 = no limit
  int step_retries = 3;    // a failed step is taken again with dt halved, up to this many times
  double energy_jump = 1e3;  // kinetic energy growing by more than this factor in one step is unstable
  // domain.outflow = spill: a mix particle that leaves the box across a side that is not periodic
  // is spilled (taken out and counted, with its fibre) rather than the sign of an unstable step.
  bool outflow_spills = false;
  double free_surface_threshold = 0.0;  // div r below this marks a free-surface particle; 0 = 1.5 (2D) / 2.4 (3D)
  double free_surface_hysteresis = 0.0;  // a free-surface particle stays one while div r < threshold + this
  bool hold_enclosed_voids = false;     // p = 0 only where the empty side is open (sim/enclosed_voids.hpp)

  bool shifting = true;  // a sheared ISPH lattice clusters without it (docs/code-notes.md, "Shifting")
  // Mix particles are kept at least this far from a wall surface, as a fraction of r0 (0 = off;
  // sim/wall_clearance).
  double wall_clearance = 0.25;
  // Fibres' interiors kept clear of the walls (sim/fibre_wall_contact); false = the paper's model,
  // contact through the end particles only.
  bool fibre_wall_contact = true;
  double shifting_coefficient = 2.0;  // A in D = A h |u| dt (Lind et al. 2012)
  double shifting_max = 0.2;          // cap on |dr| as a fraction of r0
  // Carry the velocity along a shift, u += grad u . dr. Off by default: at the tip of a jet the
  // shift points back into the sheet every step, and the correction hands the tip the faster
  // velocity of the sheet behind it each time, until it leaves as a spray particle (docs/validation.md).
  bool shifting_velocity_correction = false;

  // Fibres (sim/fibres.hpp): how their length is held, and to what relative tolerance.
  std::string fibre_constraint = "projection";  // a registered constraint (sim/fibre_constraint.hpp)
  double fibre_tolerance = 1e-5;     // |L - L0| / L0
  OptionValues fibre_constraint_parameters;  // those the constraints declare (fibres.<name>)
  // Each end is a parcel of mix; the fibre's weight beyond the mix it displaces, per end
  // [kg, kg/m in 2D], is a force m_x g on the end in the predictor (geometry/fibre_seeding.hpp).
  double fibre_excess_mass = 0.0;

  double end_time = 1.0;
  // The run ends early once the fluid's rms speed stays below rest_speed for rest_duration
  // (sim/rest_criterion.hpp); 0 = run to end_time.
  double rest_speed = 0.0;
  double rest_duration = 0.2;
  double alpha1 = 0.3;        // CFL coefficient, paper eq. 12
  CflSpeed cfl_speed = CflSpeed::relative;  // V of eq. 12 (sim/flow_speeds.hpp)
  double reach_coefficient = 1.0;  // dt <= c_r r0 / |u|_max on every particle (sim/flow_speeds.hpp)
  double alpha2 = 0.1;        // viscous coefficient, paper eq. 12 (explicit viscosity only)
  // dt <= c sqrt(h / |g|): bounds the first steps from rest, and the steps of a mix at rest
  // (docs/code-notes.md, "The body-force limit's coefficient").
  double force_coefficient = 0.1;
  // dt <= c h / sqrt(2 p_max / rho) with the symmetric pressure gradient: its 2 p_a sum V_b grad W
  // part pushes particles apart like a weakly compressible fluid whose sound speed is
  // sqrt(2 p / rho), so dt needs that wave's CFL bound (sim/time_step.hpp).
  double pressure_coefficient = 0.5;
  double fixed_dt = 0.0;      // > 0: constant time step
  double max_dt = 0.0;        // > 0: upper bound on the adaptive step

  double output_interval = 0.1;

  std::vector<WallSettings<D>> walls;

  double h() const { return h_over_r0 * r0; }
  // The predictor carries -grad p_n / rho (carried and incremental schemes).
  bool pressure_in_predictor() const { return pressure_steps.carries_pressure; }
  bool incremental_pressure() const { return pressure_steps.solves_increment; }
  // The corrector takes the symmetric gradient (the incremental scheme never does); with the
  // adaptive form the stepper decides step by step (Stepper::choose_pressure_gradient).
  bool symmetric_pressure_gradient() const {
    return pressure_gradient == PressureGradient::symmetric && !incremental_pressure();
  }
  bool adaptive_pressure_gradient() const {
    return pressure_gradient == PressureGradient::adaptive && !incremental_pressure();
  }
  double surface_threshold() const {
    return free_surface_threshold > 0.0 ? free_surface_threshold : (D == 2 ? 1.5 : 2.4);
  }
};

}  // namespace fibresph
