// A resolved scene's JSON into the typed settings of the simulation and the seeding input, one
// section of the scene at a time. The scene has been checked (scene.cpp): every key is there, of
// its type and in its range.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "geometry/casting_2d.hpp"
#include "geometry/fibre_seeding.hpp"
#include "io/scene.hpp"
#include "io/scene_internal.hpp"
#include "sim/fibre_constraint.hpp"
#include "sim/kernel.hpp"
#include "sim/yield_formulation.hpp"

namespace fibresph::io {

using nlohmann::json;

namespace {

template <int D>
Vec<D> vec(const json& j) {
  Vec<D> x;
  for (int k = 0; k < D; ++k) x[k] = j[k].get<double>();
  return x;
}

Vec<2> vec2(const json& j) { return Vec<2>(j[0].get<double>(), j[1].get<double>()); }

template <int D>
void read_domain_and_kernel(const json& s, SimulationSettings<D>& c) {
  c.domain.lower = vec<D>(s["domain"]["min"]);
  c.domain.upper = vec<D>(s["domain"]["max"]);
  for (int k = 0; k < D; ++k) c.domain.periodic[k] = s["domain"]["periodic"][k].get<bool>();
  c.outflow_spills = s["domain"]["outflow"] == "spill";
  c.gravity = vec<D>(s["gravity"]);
  c.r0 = s["resolution"]["r0"];
  c.kernel = kernel_type_from_name(s["kernel"]["type"]);
  c.h_over_r0 = s["kernel"]["h_over_r0"];
  c.gradient_correction = s["kernel"]["gradient_correction"];
}

template <int D>
void read_material_and_viscosity(const json& s, SimulationSettings<D>& c) {
  c.density = s["material"]["density"];
  c.rheology = detail::rheology(s["material"]);

  const auto& v = s["viscosity"];
  c.viscosity_scheme = viscosity_scheme_from_name(v["scheme"]);
  c.viscosity_solver = {v["solver"], v["tolerance"], v["max_iterations"]};
  c.picard_iterations = v["picard_iterations"];
  c.picard_tolerance = v["picard_tolerance"];
  c.pair_mean = v["pair_mean"].get<std::string>();
  c.stress_form_weight = v["stress_form_weight"];
  c.yield_formulation = v["yield"].get<std::string>();
  for (const auto& p : yield_formulation_parameters()) c.yield_parameters[p.parameter.name] = v[p.parameter.name];
}

template <int D>
void read_pressure_and_shifting(const json& s, SimulationSettings<D>& c) {
  const auto& p = s["pressure"];
  c.pressure_solver = {p["solver"], p["tolerance"], p["max_iterations"]};
  c.pressure_flow_tolerance = p["flow_tolerance"];
  c.pressure_scheme = p["scheme"];
  c.pressure_steps = pressure_scheme_steps(c.pressure_scheme);
  c.pressure_gradient = pressure_gradient_from_name(p["gradient"]);
  c.volume_relaxation = p["volume_relaxation"];
  c.calm_speed = p["calm_speed"];
  c.clamp_tension = p["clamp_tension"];
  c.laplacian_correction = p["laplacian_correction"];
  c.laplacian_correction_speed = p["laplacian_correction_speed"];
  c.laplacian_sweeps = p["laplacian_sweeps"];
  c.laplacian_tolerance = p["laplacian_tolerance"];
  c.free_surface_threshold = p["free_surface_threshold"];
  c.free_surface_hysteresis = p["free_surface_hysteresis"];
  c.hold_enclosed_voids = p["hold_enclosed_voids"];

  c.shifting = s["shifting"]["enabled"];
  c.shifting_coefficient = s["shifting"]["coefficient"];
  c.shifting_max = s["shifting"]["max_fraction"];
  c.shifting_velocity_correction = s["shifting"]["velocity_correction"];
  c.wall_clearance = s["boundary"]["clearance"];
}

// guards.max_speed 0: ten times the free-fall speed over the domain's diagonal plus the fastest
// speed given to the fluid or a wall.
template <int D>
void read_guards(const json& s, SimulationSettings<D>& c) {
  c.max_speed = s["guards"]["max_speed"];
  c.step_retries = s["guards"]["retries"];
  c.energy_jump = s["guards"]["energy_jump"];
  if (c.max_speed != 0.0) return;
  double fastest = 0.0;
  for (const auto& f : s["fluid"]) fastest = std::max(fastest, vec<D>(f["velocity"]).norm());
  for (const auto& w : s["walls"]) fastest = std::max(fastest, vec<D>(w["velocity"]).norm());
  const double diagonal = (vec<D>(s["domain"]["max"]) - vec<D>(s["domain"]["min"])).norm();
  c.max_speed = 10.0 * (std::sqrt(2.0 * c.gravity.norm() * diagonal) + fastest);
  if (c.max_speed == 0.0) c.max_speed = std::numeric_limits<double>::infinity();
}

template <int D>
void read_fibres(const json& s, SceneSetup<D>& setup) {
  auto& c = setup.settings;
  const auto& f = s["fibres"];
  c.fibre_constraint = f["constraint"];
  c.fibre_tolerance = f["tolerance"];
  for (const auto& p : fibre_constraint_parameters()) c.fibre_constraint_parameters[p.parameter.name] = f[p.parameter.name];
  c.fibre_wall_contact = f["wall_contact"];
  setup.seeding.fibres = {f["count"].get<int>(),     f["volume_fraction"].get<double>(), f["length"].get<double>(),
                          f["diameter"].get<double>(), f["density"].get<double>(),       f["seed"].get<std::uint64_t>()};
  if (setup.seeding.fibres.wanted()) c.fibre_excess_mass = geometry::fibre_end_excess_mass<D>(setup.seeding.fibres, c.density);
}

template <int D>
void read_time_and_output(const json& s, SimulationSettings<D>& c) {
  const auto& t = s["time"];
  c.end_time = t["end"];
  c.rest_speed = t["rest_speed"];
  c.rest_duration = t["rest_duration"];
  c.alpha1 = t["alpha1"];
  c.cfl_speed = cfl_speed_from_name(t["cfl_speed"]);
  c.reach_coefficient = t["reach_coefficient"];
  c.alpha2 = t["alpha2"];
  c.force_coefficient = t["force_coefficient"];
  c.pressure_coefficient = t["pressure_coefficient"];
  c.fixed_dt = t["dt"];
  c.max_dt = t["dt_max"];
  c.output_interval = s["output"]["interval"];
}

template <int D>
void read_seeding_lattice(const json& s, SceneSetup<D>& setup) {
  auto& g = setup.seeding;
  g.r0 = setup.settings.r0;
  g.density = setup.settings.density;
  g.layers = geometry::layers_for_support(2.0 * setup.settings.h(), g.r0);
  for (const auto& f : s["fluid"]) g.fluid.push_back({vec<D>(f["min"]), vec<D>(f["max"]), vec<D>(f["velocity"])});
  g.lattice_origin = vec<D>(s["domain"]["min"]);
  g.domain_upper = vec<D>(s["domain"]["max"]);
  if constexpr (D == 3) g.extrusion_length = s["domain"]["max"][1].get<double>() - s["domain"]["min"][1].get<double>();
  for (const auto& i : s["inclusions"]) g.inclusions.push_back({vec<D>(i["centre"]), i["radius"], i["density"]});
}

template <int D>
void read_postprocess(const json& s, SceneSetup<D>& setup) {
  const auto& p = s["postprocess"];
  auto& post = setup.postprocess;
  post.cell_size = p["cell_size"];
  post.distance_bin = p["distance_bin"];
  post.full_fraction = p["full_fraction"];
  for (const auto& section : p["sections"]) {
    PostprocessSettings::Section cut;
    cut.name = section["name"];
    for (int k = 0; k < D; ++k) {
      cut.point[k] = section["point"][k];
      cut.normal[k] = section["normal"][k];
    }
    post.sections.push_back(cut);
  }
}

// The condition a wall of the scene states, under its name.
template <int D>
WallSettings<D> wall_settings(const json& w, const std::string& name, const Vec<D>& velocity) {
  WallSettings<D> wall;
  wall.name = name;
  wall.condition = w["condition"].template get<std::string>();
  wall.velocity = velocity;
  const WallConditionEntry* condition = find_wall_condition(wall.condition);
  if (!condition) throw std::invalid_argument("unknown wall condition '" + wall.condition + "'");
  WallParameters parameters;
  for (const auto& p : condition->parameters) parameters[p.name] = w[p.name].template get<double>();
  wall.slip = wall_slip(wall.condition, parameters);
  return wall;
}

template <int D>
void add_box_walls(const json& s, SceneSetup<D>& setup) {
  for (const auto& w : s["walls"]) {
    setup.settings.walls.push_back(wall_settings<D>(w, w["name"], vec<D>(w["velocity"])));
    geometry::BoxWall<D> box;
    box.name = w["name"];
    box.lower = vec<D>(w["min"]);
    box.upper = vec<D>(w["max"]);
    box.closed.fill(true);
    for (const auto& face : w["open"])
      for (int f = 0; f < 2 * D; ++f)
        if (face.get<std::string>() == geometry::face_name(f)) box.closed[f] = false;
    setup.seeding.walls.push_back(box);
  }
}

// The casting's shapes (in 3D its cross-section, extruded along y). Each wall that
// geometry::casting_walls makes is matched to its shape by the scene key it names (moulds.0,
// hoppers.1, ...): a gate (hoppers.1.gate_open_time) has no shape of its own and is no-slip.
template <int D>
void add_casting_walls(const Scene& scene, SceneSetup<D>& setup) {
  const json& s = scene.resolved;
  const json shapes = D == 3 ? detail::cross_section(s) : s;
  auto& casting = setup.seeding.casting;
  std::map<std::string, const json*> shape_of_key;
  const auto shape_key = [&](const char* list, std::size_t i) {
    shape_of_key[detail::key_of({list, static_cast<int>(i), ""})] = &s[list][i];
  };
  for (std::size_t i = 0; i < shapes["moulds"].size(); ++i) {
    const json& m = shapes["moulds"][i];
    casting.moulds.push_back({m["name"], vec2(m["min"]), vec2(m["size"])});
    shape_key("moulds", i);
  }
  for (std::size_t i = 0; i < shapes["hoppers"].size(); ++i) {
    const json& h = shapes["hoppers"][i];
    const Vec<2> centre = vec2(h["outlet_centre"]);
    casting.hoppers.push_back({h["name"], centre[0], centre[1], h["outlet_width"], h["top_width"], h["height"],
                               h["fill_height"], h["gate_open_time"]});
    shape_key("hoppers", i);
  }
  for (std::size_t i = 0; i < shapes["cutouts"].size(); ++i) {
    const json& cut = shapes["cutouts"][i];
    casting.cutouts.push_back({cut["name"], vec2(cut["centre"]), cut["radius"]});
    shape_key("cutouts", i);
  }
  for (std::size_t i = 0; i < shapes["polygons"].size(); ++i) {
    const json& p = shapes["polygons"][i];
    geometry::PolygonWall2D polygon{p["name"], {}};
    for (const auto& x : p["vertices"]) polygon.vertices.push_back(vec2(x));
    casting.polygons.push_back(polygon);
    shape_key("polygons", i);
  }
  for (const auto& made : geometry::casting_walls(casting)) {
    const auto shape = shape_of_key.find(detail::key_of(made.made_by));
    WallSettings<D> wall;
    wall.name = made.name;
    if (shape != shape_of_key.end()) wall = wall_settings<D>(*shape->second, made.name, Vec<D>::Zero());
    wall.removed_at = made.removed_at;
    setup.settings.walls.push_back(wall);
  }
}

template <int D>
void add_mesh_walls(const json& s, SceneSetup<D>& setup) {
  for (const auto& m : s["meshes"]) {
    setup.seeding.meshes.push_back({m["name"], m["file"], m["scale"], Vec<3>(m["translate"][0], m["translate"][1], m["translate"][2])});
    setup.settings.walls.push_back(wall_settings<D>(m, m["name"], Vec<D>::Zero()));
  }
}

}  // namespace

std::string detail::key_of(const geometry::InputPart& where) {
  std::string key = where.part;
  if (where.index >= 0) key += "." + std::to_string(where.index);
  if (!where.field.empty()) key += "." + where.field;
  return key;
}

const char* const detail::auto_rheology_rule = "herschel_bulkley where n != 1, bingham where tau0 > 0, else newtonian";

std::string detail::rheology_law_name(const json& m) {
  const std::string model = m["model"];
  if (model != "auto") return model;
  return m["n"].get<double>() != 1.0 ? "herschel_bulkley" : m["tau0"].get<double>() > 0.0 ? "bingham" : "newtonian";
}

// The law reads the parameters it declares; load_scene has checked that they are there and that
// the others are neutral.
Rheology detail::rheology(const json& m) {
  const std::string name = rheology_law_name(m);
  const RheologyLawEntry* law = find_rheology_law(name);
  if (!law) throw std::invalid_argument("material.model: no rheology law '" + name + "'");
  LawParameters parameters;
  for (const auto& p : law->parameters)
    if (m.contains(p.name) && !m[p.name].is_null()) parameters[p.name] = m[p.name].get<double>();
  return Rheology(name, parameters, m["mu_max"].get<double>());
}

namespace {

}  // namespace

template <int D>
SceneSetup<D> make_setup(const Scene& scene) {
  const json& s = scene.resolved;
  SceneSetup<D> setup;
  read_domain_and_kernel(s, setup.settings);
  read_material_and_viscosity(s, setup.settings);
  read_pressure_and_shifting(s, setup.settings);
  read_guards(s, setup.settings);
  read_fibres(s, setup);
  read_time_and_output(s, setup.settings);
  read_seeding_lattice(s, setup);
  read_postprocess(s, setup);
  add_box_walls(s, setup);
  add_casting_walls(scene, setup);
  add_mesh_walls(s, setup);
  number_walls_as_seeded(setup);
  return setup;
}

// Each row found by its name: the scene's wall names are unique (scene.cpp check_wall_names), so
// no list's order has to agree with another's.
template <int D>
void number_walls_as_seeded(SceneSetup<D>& setup) {
  auto& rows = setup.settings.walls;
  std::vector<WallSettings<D>> table;
  setup.wall_shapes = geometry::seeded_walls(setup.seeding);
  for (const auto& wall : setup.wall_shapes) {
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const WallSettings<D>& w) { return w.name == wall.name; });
    if (row == rows.end()) throw std::logic_error("wall '" + wall.name + "' is seeded but has no settings");
    table.push_back(*row);
  }
  if (table.size() != rows.size()) throw std::logic_error("a wall has settings but is not seeded");
  rows = std::move(table);
}

template SceneSetup<2> make_setup<2>(const Scene&);
template SceneSetup<3> make_setup<3>(const Scene&);
template void number_walls_as_seeded<2>(SceneSetup<2>&);
template void number_walls_as_seeded<3>(SceneSetup<3>&);

}  // namespace fibresph::io
