#include "io/scene_schema.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <sstream>

#include "io/scene_internal.hpp"
#include "sim/linear_solver.hpp"
#include "sim/fibre_constraint.hpp"
#include "sim/pair_mean.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/yield_formulation.hpp"
#include "sim/wall_condition.hpp"
#include "sim/rheology_law.hpp"

namespace fibresph::io {

using nlohmann::json;

namespace {

KeySpec make_key(std::string path, KeyType type, json default_value) {
  KeySpec k;
  k.path = std::move(path);
  k.type = type;
  k.default_value = std::move(default_value);
  return k;
}

KeySpec number(std::string path, json def, std::string unit, std::string doc, std::optional<double> min = {},
               std::optional<double> max = {}, bool exclusive_min = false) {
  KeySpec k = make_key(std::move(path), KeyType::number, std::move(def));
  k.required = k.default_value.is_null();
  k.minimum = min;
  k.maximum = max;
  k.exclusive_minimum = exclusive_min;
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}
// A number whose default depends on other keys (its doc says how; io/scene.cpp fills it in).
KeySpec derived_number(std::string path, std::string unit, std::string doc, std::optional<double> min = {}) {
  KeySpec k = number(std::move(path), json(), std::move(unit), std::move(doc), min);
  k.required = false;
  return k;
}
KeySpec positive(std::string path, json def, std::string unit, std::string doc, std::optional<double> max = {}) {
  return number(std::move(path), std::move(def), std::move(unit), std::move(doc), 0.0, max, true);
}
KeySpec integer(std::string path, int def, int min, int max, std::string doc) {
  KeySpec k = make_key(std::move(path), KeyType::integer, def);
  k.minimum = min;
  k.maximum = max;
  k.doc = std::move(doc);
  return k;
}
KeySpec boolean(std::string path, bool def, std::string doc) {
  KeySpec k = make_key(std::move(path), KeyType::boolean, def);
  k.doc = std::move(doc);
  return k;
}
KeySpec choice(std::string path, std::string def, std::vector<std::string> choices, std::string doc) {
  KeySpec k = make_key(std::move(path), KeyType::string, def.empty() ? json() : json(def));
  k.required = def.empty();
  k.choices = std::move(choices);
  k.doc = std::move(doc);
  return k;
}
KeySpec text(std::string path, json def, std::string doc) {
  KeySpec k = make_key(std::move(path), KeyType::string, std::move(def));
  k.doc = std::move(doc);
  return k;
}
KeySpec vector(std::string path, json def, std::string unit, std::string doc) {
  KeySpec k = make_key(std::move(path), KeyType::vector, std::move(def));
  k.required = k.default_value.is_null();
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}
KeySpec derived_vector(std::string path, std::string unit, std::string doc) {
  KeySpec k = vector(std::move(path), json(), std::move(unit), std::move(doc));
  k.required = false;  // the default depends on the dimension
  return k;
}
KeySpec list(std::string path, bool required, std::string doc) {
  KeySpec k = make_key(std::move(path), KeyType::object_list, required ? json() : json::array());
  k.required = required;
  k.doc = std::move(doc);
  return k;
}

// The velocity condition keys every list of walls has (walls, moulds, hoppers, cut-outs, polygons).
// From the registry of wall conditions (sim/wall_condition.hpp): the choices, and each parameter a
// condition reads, 0 (unused) by default and > 0 where its condition is chosen (check_wall_conditions).
std::vector<KeySpec> wall_condition_keys(const std::string& list) {
  std::string doc = "Velocity condition at the surface:";
  for (const auto& condition : wall_conditions()) {
    doc += " " + condition.name;
    for (std::size_t i = 0; i < condition.parameters.size(); ++i) doc += (i ? ", " : " (") + condition.parameters[i].name;
    doc += std::string(condition.parameters.empty() ? "" : ")") + ", " + condition.doc;
  }
  const auto names = wall_condition_names();
  std::vector<KeySpec> keys = {choice(list + ".condition", names.front(), names, doc)};
  for (const auto& shared : wall_condition_parameters()) {
    keys.push_back(number(list + "." + shared.parameter.name, 0.0, shared.parameter.unit,
                          shared.parameter.doc + " Taken by: " + shared.takers_list() + " (> 0 there; 0 elsewhere).", 0.0));
  }
  return keys;
}

// material.model and the parameters of the laws, from the registry (sim/rheology_law.hpp).
std::vector<KeySpec> rheology_keys() {
  std::vector<KeySpec> keys;
  const auto parameters = rheology_law_parameters();
  for (const auto& shared : parameters) {
    const LawParameter& p = shared.parameter;
    const std::string laws = shared.takers_list();
    KeySpec k = number("material." + p.name, p.default_value ? json(*p.default_value) : json(), p.unit,
                       p.doc + " Taken by: " + laws + ".", p.minimum, p.maximum, p.exclusive_minimum);
    // Required by the schema only where every law needs it; else check_material asks for it.
    k.required = !p.default_value && shared.takers.size() == rheology_laws().size();
    keys.push_back(k);
  }
  std::string doc = std::string("Rheology law. auto: ") + detail::auto_rheology_rule + ".";
  for (const auto& law : rheology_laws()) {
    doc += " " + law.name + " (";
    for (std::size_t i = 0; i < law.parameters.size(); ++i) doc += (i ? ", " : "") + law.parameters[i].name;
    doc += "): " + law.doc;
    for (const auto& p : law.parameters)  // what a shared key means in this law, where the key's own doc does not say
      for (const auto& shared : parameters)
        if (shared.parameter.name == p.name && shared.parameter.doc != p.doc) doc += " " + p.name + ": " + p.doc;
  }
  auto names = rheology_law_names();
  names.insert(names.begin(), "auto");
  keys.push_back(choice("material.model", "auto", names, doc));
  return keys;
}

// A key whose choices are a registry's entries: `lead`, then each entry's "name, doc". `automatic`,
// where given, is the doc of an "auto" choice that io resolves (scene.cpp), listed first; the
// first choice is the default.
template <class Entry>
KeySpec registry_choice(const std::string& key, const std::vector<Entry>& entries, const std::string& lead,
                        const std::string& automatic = "") {
  std::string doc = lead;
  std::vector<std::string> names;
  if (!automatic.empty()) names.push_back("auto");
  for (std::size_t k = 0; k < entries.size(); ++k) {
    doc += std::string(k ? "; " : " ") + entries[k].name + ", " + entries[k].doc;
    names.push_back(entries[k].name);
  }
  if (!automatic.empty()) doc += "; auto, " + automatic;
  return choice(key, names.front(), names, doc + ".");
}

// The keys <section>.<name> of the parameters a registry's entries declare, each with the entries
// that take it (an option reads its own: sim/registry.hpp option_value), after the key `after`.
template <class Shared>
void add_option_parameters(std::vector<KeySpec>& keys, const std::string& section, const std::vector<Shared>& parameters,
                           const std::string& after) {
  auto at = std::find_if(keys.begin(), keys.end(), [&](const KeySpec& k) { return k.path == after; });
  if (at == keys.end()) throw std::logic_error("no key '" + after + "' to put the option parameters after");
  std::vector<KeySpec> added;
  for (const auto& shared : parameters) {
    const OptionParameter& p = shared.parameter;
    const std::string key = section + "." + p.name;
    const std::string doc = p.doc + " Taken by: " + shared.takers_list() + ".";
    const std::optional<double> maximum = std::isfinite(p.maximum) ? std::optional<double>(p.maximum) : std::nullopt;
    const int most = maximum ? static_cast<int>(std::min(*maximum, double(std::numeric_limits<int>::max())))
                             : std::numeric_limits<int>::max();
    added.push_back(p.integer ? integer(key, static_cast<int>(p.default_value), 1, most, doc)
                              : positive(key, p.default_value, p.unit, doc, maximum));
  }
  keys.insert(at + 1, added.begin(), added.end());
}

// pressure.scheme from the registry of pressure schemes (sim/pressure_scheme.hpp).
KeySpec pressure_scheme_key() {
  return registry_choice("pressure.scheme", pressure_schemes(), "How the pressure enters the step:",
                         "carried where the mix has a yield stress (it must be able to stop: docs/validation.md, \"Arrest and "
                         "volume\") and plain otherwise (model only what a scene needs)");
}

// fibres.constraint from the registry of fibre constraints (sim/fibre_constraint.hpp).
KeySpec fibre_constraint_key() {
  std::string doc = "How the length is held:";
  const auto& constraints = fibre_constraints();
  for (std::size_t k = 0; k < constraints.size(); ++k)
    doc += std::string(k == 0 ? " " : k + 1 == constraints.size() ? " or " : ", ") + constraints[k].name + " (" +
           constraints[k].doc + ")";
  const auto names = fibre_constraint_names();
  return choice("fibres.constraint", names.front(), names, doc + ".");
}

// viscosity.pair_mean from the registry of pair means (sim/pair_mean.hpp).
KeySpec pair_mean_key() {
  std::string doc = "Viscosity mu_ab of a particle pair in the viscous operator (non-Newtonian scenes):";
  for (const auto& mean : pair_means()) doc += " " + mean.name + ", " + mean.doc;
  const auto names = pair_mean_names();
  return choice("viscosity.pair_mean", names.front(), names, doc);
}

// viscosity.yield from the registry of yield formulations (sim/yield_formulation.hpp).
KeySpec yield_formulation_key() {
  return registry_choice("viscosity.yield", yield_formulations(), "How the yield stress enters the viscous step:");
}

// A KeySpec that must be given.
KeySpec required(KeySpec key) {
  key.required = true;
  return key;
}

// The scene's name, its box, gravity, resolution and kernel.
std::vector<KeySpec> scene_keys() {
  return {
      text("name", "", "Name of the scene, shown in logs; defaults to the file name."),
      text("description", "", "Free text describing the scene."),

      vector("domain.min", json(), "m", "Lower corner of the simulation box (2 or 3 numbers; sets the dimension)."),
      vector("domain.max", json(), "m", "Upper corner of the simulation box."),
      choice("domain.outflow", "stop", {"stop", "spill"},
             "What becomes of mix that leaves the box across a side that is not periodic. stop: it ends the run as unstable (exit 3), "
             "since a step that blows up throws particles out of the box. spill: it has left the model (a splash over a mould's rim); "
             "it is taken out, a fibre with it when one of its ends leaves, and counted in metrics.csv's spilled_fraction, and the run "
             "goes on; a blow-up is then caught only by the other guards (the paper scenes take it)."),
      {"domain.periodic", KeyType::flags, json(), false, {}, {}, false, {}, "",
       "Per axis, true for a periodic axis (default all false). Its length must be a whole number of r0 "
       "and at least two kernel supports."},

      derived_vector("gravity", "m/s^2", "Body force per unit mass; default -9.81 along y (2D) or z (3D)."),

      positive("resolution.r0", json(), "m", "Initial particle spacing."),
      positive("resolution.max_particles", 2e7, "", "Most particles the domain may hold at spacing r0 (domain volume / r0^D): a scene above it is refused before anything is seeded, so that a mistyped r0 cannot exhaust memory."),

      registry_choice("kernel.type", kernel_types(), "Smoothing kernel (support 2h):"),
      number("kernel.h_over_r0", 1.3, "-", "Smoothing length h as a multiple of r0.", 1.0, 3.0),
      boolean("kernel.gradient_correction", true,
              "Kernel-gradient correction (exact gradients of linear fields, also at the free surface).")
  };
}

// The mix: its density, the keys of the registered rheology laws, the viscosity cap.
std::vector<KeySpec> material_keys() {
  std::vector<KeySpec> keys = {positive("material.density", json(), "kg/m^3", "Density of the mix.")};
  const auto laws = rheology_keys();
  keys.insert(keys.end(), laws.begin(), laws.end());
  keys.push_back(number("material.mu_max", 0.0, "Pa s", "Cap on the effective viscosity (bi-viscosity model); 0 = no cap.", 0.0));
  return keys;
}

// The walls, each list of them followed by the velocity condition keys every wall list has.
std::vector<KeySpec> wall_keys() {
  std::vector<KeySpec> keys;
  const auto add = [&](std::vector<KeySpec> list, const std::string& name) {
    const auto conditions = wall_condition_keys(name);
    keys.insert(keys.end(), list.begin(), list.end());
    keys.insert(keys.end(), conditions.begin(), conditions.end());
  };
  add({
      list("walls", false, "Rigid container walls: boundary particles in layers that fill the kernel support."),
      text("walls[].name", "", "Name used in messages; default wall<index>. Each wall's name is its own (no two walls of any list share one, and a hopper with a gate also takes NAME_gate): the wall table finds a wall by it."),
      choice("walls[].type", "box", {"box"}, "Shape: an axis-aligned box whose inside holds the fluid."),
      vector("walls[].min", json(), "m", "Lower corner of the box inside."),
      vector("walls[].max", json(), "m", "Upper corner of the box inside."),
      {"walls[].open", KeyType::faces, json::array(), false, {}, {}, false, {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"},
       "", "Faces left open (no wall), e.g. [\"ymax\"] for an open-topped tank; faces along a periodic axis must be open."},
      derived_vector("walls[].velocity", "m/s", "Tangential velocity of the wall surface (a lid, a belt); default 0.")
      }, "walls[]");
  add({
      list("moulds", false, "Open-topped moulds (the paper's 200 x 200 mm section), walls built with CGAL, 2 x layers x r0 thick. In 3D every casting shape is its x-z cross-section (z up) extruded along y, over a domain periodic in y: a slice of a long beam."),
      text("moulds[].name", "", "Name used in messages and metrics; default mould<index>. Each wall's name is its own (no two walls of any list share one, and a hopper with a gate also takes NAME_gate): the wall table finds a wall by it."),
      vector("moulds[].min", json(), "m", "Lower left corner of the mould cavity."),
      vector("moulds[].size", json(), "m", "Width and height of the cavity (3D: width, the periodic length, height).")
      }, "moulds[]");
  add({
      list("hoppers", false, "Hoppers with straight sides and a bottom outlet, holding the mix at t = 0."),
      text("hoppers[].name", "", "Name used in messages and metrics; default hopper<index>. Each wall's name is its own (no two walls of any list share one, and a hopper with a gate also takes NAME_gate): the wall table finds a wall by it."),
      vector("hoppers[].outlet_centre", json(), "m", "Centre of the outlet opening (its height is the outlet's)."),
      positive("hoppers[].outlet_width", json(), "m", "Width of the outlet opening (at least 3 r0)."),
      positive("hoppers[].top_width", json(), "m", "Width at the top (>= outlet_width; equal for vertical sides)."),
      positive("hoppers[].height", json(), "m", "Height of the sides above the outlet."),
      number("hoppers[].fill_height", 0.0, "m", "Height of the mix above the outlet at t = 0; 0 = just enough to fill the moulds.", 0.0),
      number("hoppers[].gate_open_time", 0.0, "s", "A gate closes the outlet until this time; 0 = no gate (the mix is released at t = 0).", 0.0)
      }, "hoppers[]");
  add({
      list("cutouts", false, "Solid circular cut-outs (duct formers), e.g. the paper's 90 mm circle at the mould centre; in 3D cylinders along y."),
      text("cutouts[].name", "", "Name used in messages; default cutout<index>. Each wall's name is its own (no two walls of any list share one, and a hopper with a gate also takes NAME_gate): the wall table finds a wall by it."),
      vector("cutouts[].centre", json(), "m", "Centre of the circle."),
      positive("cutouts[].radius", json(), "m", "Radius of the circle.")
      }, "cutouts[]");
  add({
      list("polygons", false, "2D only: solid walls of the user's own shape, each a simple polygon (in 3D: meshes)."),
      text("polygons[].name", "", "Name used in messages; default polygon<index>. Each wall's name is its own (no two walls of any list share one, and a hopper with a gate also takes NAME_gate): the wall table finds a wall by it."),
      {"polygons[].vertices", KeyType::point_list, json(), true, {}, {}, false, {}, "m",
       "Corners of the polygon in order (either orientation), at least three; it must not cross itself."}
      }, "polygons[]");
  add({
      list("meshes", false, "3D only: solid walls of the user's own shape, each bounded by a closed triangle mesh (STL, OFF, OBJ or PLY; the solid is inside it). Fluid blocks and hopper fills are clipped to the space outside them. They may touch other walls but should not cross them."),
      text("meshes[].name", "", "Name used in messages; default mesh<index>. Each wall's name is its own (no two walls of any list share one, and a hopper with a gate also takes NAME_gate): the wall table finds a wall by it."),
      required(text("meshes[].file", json(), "Mesh file; a relative path is relative to the scene file's folder.")),
      positive("meshes[].scale", 1.0, "-", "Factor applied to the mesh's coordinates (about the origin) before the translation, e.g. 0.001 for a mesh in millimetres."),
      derived_vector("meshes[].translate", "m", "Shift applied after scaling; default 0.")
      }, "meshes[]");
  return keys;
}

// What is in the mix at the start: rigid inclusions and blocks of fluid.
std::vector<KeySpec> mix_keys() {
  return {
      list("inclusions", false, "Rigid inclusions in the mix (a coarse aggregate, a steel insert): each a disc (2D) or ball (3D) of mix particles that moves as one rigid body, held by the yield stress or sinking through the mix. Its weight beyond the mix it displaces acts on its particles; its inertia is the mix's. It must lie wholly in the mix, clear of walls and of the other inclusions."),
      vector("inclusions[].centre", json(), "m", "Centre of the disc or ball."),
      positive("inclusions[].radius", json(), "m", "Radius; at least about r0 (a body of four particles or more)."),
      positive("inclusions[].density", 2650.0, "kg/m^3", "Density of the body (2650: quartz aggregate); its excess over the mix's is its weight in the mix."),

      list("fluid", false, "Blocks of fluid, each filled with particles on a lattice of spacing r0 (needed unless a hopper holds the mix)."),
      vector("fluid[].min", json(), "m", "Lower corner of the block."),
      vector("fluid[].max", json(), "m", "Upper corner of the block."),
      derived_vector("fluid[].velocity", "m/s", "Initial velocity of the block; default 0.")
  };
}

// The time step, the end of the run, frames and post-processing.
std::vector<KeySpec> time_and_output_keys() {
  return {
      positive("time.end", json(), "s", "Simulated time at which the run ends."),
      positive("time.alpha1", 0.3, "-", "CFL coefficient of paper eq. 12: dt <= alpha1 r0 / V, V as time.cfl_speed says (the paper takes 0.1 on each particle's own speed). 0.3 is the largest measured that costs no accuracy: the 2D slump deposit ends 1.85 r0 off lubrication's profile at 0.3 as at 0.1 (1.88 r0), and 2.44 r0 off at 0.4, past its test's 2 r0; every hard case runs to its end at 0.3 and 0.4 (docs/benchmarks.md, \"Issue 25: amg_pcg by default\"); 0.5 throws water out of the 2:1 column's tank.", 1.0),
      registry_choice("time.cfl_speed", cfl_speeds(), "The speed V of eq. 12's CFL bound:"),
      positive("time.reach_coefficient", 1.0, "-", "Reach bound on every particle, spray included: dt <= c r0 / |u|_max, so that a particle moves less than the support per step and meets what it closes on (the bulk, a wall beyond its support) within reach; the CFL bound of time.cfl_speed = relative does not see a body outside the support.", 2.0),
      positive("time.alpha2", 0.1, "-", "Viscous coefficient of paper eq. 12: dt <= alpha2 r0^2 rho / mu (explicit viscosity).", 1.0),
      positive("time.force_coefficient", 0.1, "-", "Body-force limit dt <= c sqrt(h / |g|); bounds dt while the mix is nearly at rest (0.25 let a settled casting blow up).", 1.0),
      positive("time.pressure_coefficient", 0.5, "-", "Pressure-wave limit dt <= c h / sqrt(2 p_max / rho) of the symmetric pressure gradient (pressure.gradient = symmetric, pressure.scheme not incremental), whose pair forces act like a compressible fluid with that sound speed; it binds at fine r0, where it is smaller than the CFL and body-force limits (without it the 1e6-particle dam break blew up).", 10.0),
      number("time.rest_speed", 0.0, "m/s", "End of filling: the run stops before time.end once the mix's rms speed sqrt(2 E_k / M) has stayed below this for time.rest_duration (counted once every gate is open); 0 = run to time.end.", 0.0),
      positive("time.rest_duration", 0.2, "s", "How long the mix must stay below time.rest_speed."),
      number("time.dt", 0.0, "s", "Fixed time step; 0 = adaptive (eq. 12).", 0.0),
      number("time.dt_max", 0.0, "s", "Upper bound on the adaptive time step; 0 = none.", 0.0),

      number("output.interval", 0.0, "s", "Simulated time between frames; 0 = time.end / 50.", 0.0),

      number("postprocess.cell_size", 0.0, "m", "Cell size of the orientation-tensor grid (orientation.pvd) over the moulds (the domain without moulds); 0 = one fibre length.", 0.0),
      positive("postprocess.distance_bin", 0.005, "m", "Width of the wall-distance bins of wall_distance.csv."),
      positive("postprocess.full_fraction", 0.98, "-", "The mould counts as full once its fill fraction reaches this (fill.csv, report).", 1.0),
      list("postprocess.sections", false, "Sections (cut lines in 2D, planes in 3D) across which fibres are counted (sections.csv); default: each mould's mid-height and mid-width."),
      text("postprocess.sections[].name", "", "Name used in sections.csv; default section<index>."),
      vector("postprocess.sections[].point", json(), "m", "A point of the section."),
      vector("postprocess.sections[].normal", json(), "-", "Normal of the section (need not be unit length).")
  };
}

// The viscous step (paper eq. 5).
std::vector<KeySpec> viscosity_keys() {
  const auto solvers = linear_solver_names();
  std::vector<KeySpec> keys{
      registry_choice("viscosity.scheme", viscosity_schemes(), "How the viscous term is stepped:"),
      choice("viscosity.solver", "amg_pcg", solvers, "Linear solver of the implicit viscous system. amg_pcg (hypre's multigrid-preconditioned CG, coarsened aggressively for the two or three velocity components a particle) took the paper's square casting at 4000 particles to 0.3 s in 33 s against IC-CG's 55 s (1 thread), whose re-ordering and factorisation each step took 38 % of it (docs/benchmarks.md, \"Issue 25: amg_pcg by default\"); its kept hierarchy goes into checkpoints."),
      positive("viscosity.tolerance", 1e-6, "-", "Relative residual of the viscous solve. 1e-6: the predictor u* is projected afterwards, and on the paper's square casting at 4000 particles to 0.5 s 1e-6 took 14 % less time than 1e-8 (35 against 50 viscous iterations a step) for the same fill to the digit and 0.3 % less kinetic energy (docs/benchmarks.md, \"Issue 25: amg_pcg by default\").", 1e-2),
      integer("viscosity.max_iterations", 1000, 1, 1000000, "Iteration limit of a Krylov viscous solve."),
      integer("viscosity.picard_iterations", 5, 1, 100, "Most Picard sweeps on mu(u*) per step (non-Newtonian scenes only); 1 = viscosity lagged from the last step, which can lock a spurious plug onto a wall when dt is far above the viscous time r0^2 rho / eta."),
      positive("viscosity.picard_tolerance", 1e-3, "-", "Relative change of u* that ends the Picard sweeps."),
      pair_mean_key(),
      number("viscosity.stress_form_weight", 0.8, "-",
             "Non-Newtonian scenes: weight w of the stress form div(mu (grad u + grad u^T)) of the viscous term, blended with Morris's operator "
             "((1 - w) Morris + w stress form) on particles whose neighbours' supports hold no wall or free-surface particle, through a deferred correction "
             "inside the Picard sweeps; it puts a yield surface where the exact one is (docs/validation.md). 0 = Morris's operator alone; "
             "w = 1 would leave the stress form's odd-even velocity mode undamped.", 0.0, 0.95),
      yield_formulation_key()
  };
  add_option_parameters(keys, "viscosity", yield_formulation_parameters(), "viscosity.yield");
  return keys;
}

// The pressure step (paper eqs. 9-10).
std::vector<KeySpec> pressure_keys() {
  const auto solvers = linear_solver_names();
  return {
      choice("pressure.solver", "amg_pcg", solvers, "Linear solver of the pressure Poisson equation. amg_pcg (hypre's multigrid-preconditioned CG, whose iterations stay near constant as N grows) is the fastest at every size measured, from 225 unknowns on; it keeps its hierarchy from step to step, and a checkpoint carries it, so a resumed run goes on bit for bit (docs/benchmarks.md, \"Issue 25: amg_pcg by default\"). cg_ichol's cost grows as N^1.5."),
      positive("pressure.tolerance", 1e-8, "-", "Relative residual of the PPE solve in a calm step (the mix's rms speed below pressure.calm_speed): at rest the solve's residual is what moves the mix (a hydrostatic tank in 3D: a spurious speed of 7e-5 sqrt(g H) at 1e-8, 6e-4 at 1e-6).", 1e-2),
      positive("pressure.flow_tolerance", 1e-4, "-", "Relative residual of the PPE solve in flow (rms speed at least pressure.calm_speed; never tighter than pressure.tolerance): far below the discretisation's own error there. The peers' dam break at 3969 particles, 2 threads, one bench run: 1.80 s at 1e-4, 2.31 s at 1e-5 and 2.42 s at 1e-8, the front's arrival 1.88, 1.78 and 1.84 % off the reference; at 19 881 particles 22.0 s against 29.5 s, 0.63 % against 1.07 % (docs/benchmarks.md, \"Issue 25: a CFL bound on the relative speed\"). Every test passes at it.", 1e-2),
      integer("pressure.max_iterations", 2000, 1, 1000000, "Iteration limit of a Krylov PPE solve."),
      pressure_scheme_key(),
      registry_choice("pressure.gradient", pressure_gradients(), "Pressure gradient of the corrector (eq. 10):",
                      "adaptive with pressure.scheme = carried and symmetric otherwise (pressure.scheme = incremental always "
                      "uses corrected)"),
      positive("pressure.calm_speed", 0.01, "m/s",
               "The mix's rms speed below which a step is calm: the PPE solves to pressure.tolerance instead of pressure.flow_tolerance, and with pressure.gradient = adaptive the corrector takes the corrected gradient (it goes back to the symmetric one above three times this speed)."),
      derived_number("pressure.volume_relaxation", "s",
                     "Density invariance (Asai et al. 2012): the PPE also relaxes each particle's packing towards the rest lattice's with this relaxation time (at most half the error per step), so that a free-surface body keeps its volume; where a free surface truncates the support only compression counts (sim/volume_correction.hpp). 0 = off. Default 0.01 s with pressure.scheme = carried (its corrected gradient grows round-off without it), 0 otherwise.", 0.0),
      boolean("pressure.clamp_tension", true,
              "With the symmetric gradient, negative pressure counts as zero in the corrector wherever the mix has a free surface (it cannot pull on itself; the tension of an impact would collapse particles). Closed regions are left alone."),
      boolean("pressure.laplacian_correction", true,
              "Deferred correction making the PPE exact for linear pressure at the free surface."),
      derived_number("pressure.laplacian_correction_speed", "m/s", "The correction's sweeps run only in steps whose mix has a free surface and an rms speed sqrt(2 E_k / M) below this: a free surface at rest, where they make the hydrostatic pressure exact. In flow they cost up to 20 PPE solves a step for little accuracy (the peers' dam break: front arrival 1.66 % off with them, 2.0-2.3 % without, at 3969 particles, in a third of the time with IC-CG: 36 s against 114 s on 2 threads). 0 = in every step. Default 0.01 m/s, and 0 with fibres.constraint = penalty: the paper's penalty loop lost its fibres at 0.44 s in the coarse cut-out casting without the sweeps in flow (docs/benchmarks.md, \"Issue 25, first steps\").", 0.0),
      integer("pressure.laplacian_sweeps", 20, 0, 1000, "Most correction sweeps per step."),
      positive("pressure.laplacian_tolerance", 1e-6, "-", "Relative pressure change that ends the sweeps."),
      number("pressure.free_surface_threshold", 0.0, "-",
             "Free surface where div r is below this; 0 = 1.5 (2D) / 2.4 (3D) (Lind et al. 2012).", 0.0, 3.0),
      number("pressure.free_surface_hysteresis", 0.05, "-",
             "A free-surface particle stays one until div r exceeds the threshold by this much (an interior one becomes one below the threshold): at rest, a particle whose div r sits at the threshold would otherwise flip between p = 0 and an unknown from step to step, and each flip kicks the mix around it at about g dt (docs/validation.md, \"Arrest and volume\"). 0 = the plain threshold.", 0.0, 1.0),
      boolean("pressure.hold_enclosed_voids", false,
              "A pocket of air enclosed by the mix keeps the pressure of the mix around it: only free-surface particles whose empty side is connected to the outside get p = 0 (sim/enclosed_voids.hpp; frames mark the others free_surface = 2). Off, every pocket is at p = 0 and the mix around it flows in under its head, as the paper has it. In a splashing pour a pocket that bursts drops from the impact's pressure to 0 in one step and throws mix out (docs/validation.md), so the arrest scheme leaves this off.")
  };
}

// Guards, fibres, the walls' clearance and particle shifting.
std::vector<KeySpec> guard_fibre_and_shifting_keys() {
  std::vector<KeySpec> keys{
      number("guards.max_speed", 0.0, "m/s",
             "A fluid particle faster than this ends the run as unstable (exit 3); 0 = 10 x (sqrt(2 |g| L) + the fastest initial or wall speed), L the domain diagonal.",
             0.0),
      integer("guards.retries", 3, 0, 20, "A step that fails a guard is taken again from the state before it with dt halved, up to this many times (logged), before the run ends as unstable (exit 3)."),
      number("guards.energy_jump", 1e3, "-", "The run is unstable when the mix's kinetic energy grows by more than this factor in one step (above the energy of the mix moving at sqrt(|g| r0)).", 2.0),

      number("fibres.volume_fraction", 0.0, "-", "Steel fibres as a fraction of the mix volume (area in 2D, a fibre counting as the strip L d); the paper uses 0.025. 0 = no fibres (unless fibres.count is set); otherwise in (0, 0.2].", 0.0, 0.2),
      integer("fibres.count", 0, 0, 10000000, "Number of fibres, given directly (the paper exaggerated it to show the method); overrides fibres.volume_fraction. 0 = from the volume fraction."),
      positive("fibres.length", 0.03, "m", "Fibre length L0; must exceed the kernel support 2h (the two ends must never be neighbours) and fit the moulds."),
      positive("fibres.diameter", 5e-4, "m", "Fibre diameter; at most r0."),
      positive("fibres.density", 7850.0, "kg/m^3", "Fibre density (steel). Each end particle is a parcel of mix; the fibre's weight beyond the mix it displaces, (rho_s - rho) V_f / 2 per end, acts on the end as a force (its inertia is the parcel's, so a fibre falling freely through air would fall faster than g by that weight over the parcel's mass)."),
      fibre_constraint_key(),
      positive("fibres.tolerance", 1e-5, "-", "Largest relative length error |L - L0| / L0 a fibre may have after a step.", 1e-2),
      boolean("fibres.wall_contact", true, "Keep each fibre's interior r0/4 clear of the walls (moved out along the wall normal, at most r0/10 per step), so that a fibre cannot cut a wall's corner or chord the cut-out. false = the paper's model: contact through the end particles only."),
      integer("fibres.seed", 1, 0, 2147483647, "Seed of the random fibre positions and directions (the same seed gives the same fibres)."),

      number("boundary.clearance", 0.25, "r0", "Mix particles are kept at least this far from every wall surface (a fraction of r0; the wall layer stands r0/2 behind it). A free-surface particle has p = 0, so the wall's pressure condition does not hold it: on a sloping free-slip or friction wall it would sink in. 0 = off.", 0.0, 0.5),
      boolean("shifting.enabled", true, "Fickian particle shifting (Lind et al. 2012), off in unyielded plugs. Without it ISPH particles cluster in shear flow until the run blows up (Poiseuille: 3-5 s)."),
      positive("shifting.coefficient", 2.0, "-", "A in D = A h |u| dt.", 100.0),
      positive("shifting.max_fraction", 0.2, "-", "Largest shift per step as a fraction of r0.", 1.0),
      boolean("shifting.velocity_correction", false, "Carry the velocity along a shift (u += grad u . dr, Lind et al. 2012). Off by default: at a jet's tip it feeds the tip the faster velocity behind it step after step, until it leaves as spray (docs/validation.md).")
  };
  add_option_parameters(keys, "fibres", fibre_constraint_parameters(), "fibres.tolerance");
  return keys;
}

std::vector<KeySpec> build() {
  std::vector<KeySpec> keys;
  for (const auto& part : {scene_keys(), material_keys(), wall_keys(), mix_keys(), time_and_output_keys(), viscosity_keys(),
                           pressure_keys(), guard_fibre_and_shifting_keys()})
    keys.insert(keys.end(), part.begin(), part.end());
  return keys;
}

std::string type_name(const KeySpec& k) {
  switch (k.type) {
    case KeyType::number: return "number";
    case KeyType::integer: return "integer";
    case KeyType::boolean: return "boolean";
    case KeyType::string: return "string";
    case KeyType::vector: return "vector";
    case KeyType::flags: return "list of booleans";
    case KeyType::faces: return "list of faces";
    case KeyType::object_list: return "list of objects";
    case KeyType::point_list: return "list of points";
  }
  return "?";
}

}  // namespace

const std::vector<KeySpec>& scene_schema() {
  static const std::vector<KeySpec> schema = build();
  return schema;
}

const KeySpec* find_key(const std::string& schema_path) {
  for (const auto& k : scene_schema())
    if (k.path == schema_path) return &k;
  return nullptr;
}


namespace {
// A Markdown table cell: a '|' in the text (|u|, |g|) would end the cell.
std::string table_cell(const std::string& text) {
  std::string cell;
  for (const char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}
}  // namespace

std::string scene_schema_markdown() {
  std::ostringstream out;
  out << "# Scene format\n\n"
         "A scene is one JSON file (see `examples/`). SI units everywhere. Keys are grouped by their first\n"
         "part; `walls[]` and `fluid[]` are lists of objects. Any key can be overridden on the command line\n"
         "with `--set key.path=value` (list items by index: `--set walls.0.condition=free_slip`).\n"
         "Unknown keys, wrong types and out-of-range values are refused with the key path, the value and\n"
         "the reason (exit status 2, before any output is written). The fully resolved scene, defaults\n"
         "included, is written to `DIR/scene.json` of every run.\n\n"
         "This page is generated by `fibresph keys` from the table the program validates against.\n\n"
         "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : scene_schema()) {
    std::string def = k.required ? "required" : k.default_value.is_null() ? "see meaning" : k.default_value.dump();
    if (def == "\"\"") def = "see meaning";
    std::string allowed;
    if (!k.choices.empty()) {
      for (std::size_t i = 0; i < k.choices.size(); ++i) allowed += (i ? ", " : "") + std::string("`") + k.choices[i] + "`";
    } else if (k.minimum || k.maximum) {
      std::ostringstream range;
      if (k.minimum) range << (k.exclusive_minimum ? "> " : ">= ") << *k.minimum;
      if (k.minimum && k.maximum) range << ", ";
      if (k.maximum) range << "<= " << *k.maximum;
      allowed = range.str();
    }
    out << "| `" << k.path << "` | " << type_name(k) << " | " << (k.unit.empty() ? "" : k.unit) << " | " << def
        << " | " << allowed << " | " << table_cell(k.doc) << " |\n";
  }
  return out.str();
}

}  // namespace fibresph::io
