#include "io/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "geometry/casting_2d.hpp"
#include "geometry/solid_2d.hpp"
#include "geometry/solid_3d.hpp"
#include "io/scene_internal.hpp"
#include "io/scene_schema.hpp"
#include "sim/kernel.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/yield_formulation.hpp"
#include "sim/wall_condition.hpp"

namespace fibresph::io {

using nlohmann::json;

namespace {

std::string show(const json& value) {
  if (value.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value.get<double>());
    return text;
  }
  std::string s = value.dump();
  return s.size() > 80 ? s.substr(0, 77) + "..." : s;
}

}  // namespace

void detail::fail(const std::string& source, const std::string& key, const std::string& message) {
  throw SceneError("scene '" + source + "': " + (key.empty() ? "" : "key '" + key + "': ") + message);
}

namespace {

using detail::fail;

// A value under check and where it is, for the messages.
struct CheckedValue {
  const std::string& source;
  const std::string& key;
  const json& value;
  [[noreturn]] void bad(const std::string& why) const { fail(source, key, "value " + show(value) + " " + why); }
};

void check_number(const CheckedValue& checked, const KeySpec& spec) {
  const json& value = checked.value;
  if (!value.is_number()) checked.bad("is not a number");
  if (spec.type == KeyType::integer && !value.is_number_integer()) checked.bad("is not an integer");
  const double v = value.get<double>();
  if (!std::isfinite(v)) checked.bad("is not finite");
  if (spec.minimum) {
    if (spec.exclusive_minimum && !(v > *spec.minimum))
      checked.bad("is out of range (must be > " + show(*spec.minimum) + ")");
    if (!spec.exclusive_minimum && v < *spec.minimum)
      checked.bad("is out of range (must be >= " + show(*spec.minimum) + ")");
  }
  if (spec.maximum && v > *spec.maximum) checked.bad("is out of range (must be <= " + show(*spec.maximum) + ")");
}

void check_string(const CheckedValue& checked, const KeySpec& spec) {
  const json& value = checked.value;
  if (!value.is_string()) checked.bad("is not a string");
  if (spec.choices.empty()) return;
  bool known = false;
  std::string options;
  for (const auto& c : spec.choices) {
    known = known || value.get<std::string>() == c;
    options += (options.empty() ? "" : ", ") + c;
  }
  if (!known) checked.bad("is not one of: " + options);
}

void check_vector(const CheckedValue& checked, int dimension) {
  const json& value = checked.value;
  if (!value.is_array() || static_cast<int>(value.size()) != dimension)
    checked.bad("must be a list of " + std::to_string(dimension) + " numbers (the scene is " +
                std::to_string(dimension) + "D)");
  for (const auto& x : value)
    if (!x.is_number() || !std::isfinite(x.get<double>())) checked.bad("must hold finite numbers only");
}

void check_flags(const CheckedValue& checked, int dimension) {
  const json& value = checked.value;
  if (!value.is_array() || static_cast<int>(value.size()) != dimension)
    checked.bad("must be a list of " + std::to_string(dimension) + " booleans");
  for (const auto& x : value)
    if (!x.is_boolean()) checked.bad("must hold true or false only");
}

void check_faces(const CheckedValue& checked, const KeySpec& spec, int dimension) {
  const json& value = checked.value;
  if (!value.is_array()) checked.bad("must be a list of face names");
  for (const auto& x : value) {
    bool known = false;
    for (int f = 0; f < 2 * dimension; ++f) known = known || (x.is_string() && x.get<std::string>() == spec.choices[f]);
    if (!known) checked.bad("holds " + show(x) + ", which is not a face of a " + std::to_string(dimension) + "D box");
  }
}

void check_point_list(const CheckedValue& checked, int dimension) {
  const json& value = checked.value;
  if (!value.is_array() || value.size() < 3) checked.bad("must be a list of at least three points");
  for (const auto& point : value) {
    if (!point.is_array() || static_cast<int>(point.size()) != dimension)
      checked.bad("must hold points of " + std::to_string(dimension) + " numbers");
    for (const auto& x : point)
      if (!x.is_number() || !std::isfinite(x.get<double>())) checked.bad("must hold finite numbers only");
  }
}

// Checks one value against its spec; key is the concrete path (walls.0.min) for messages.
void check_value(const std::string& source, const std::string& key, const KeySpec& spec, const json& value,
                 int dimension) {
  const CheckedValue checked{source, key, value};
  switch (spec.type) {
    case KeyType::number:
    case KeyType::integer:
      check_number(checked, spec);
      break;
    case KeyType::boolean:
      if (!value.is_boolean()) checked.bad("is not true or false");
      break;
    case KeyType::string:
      check_string(checked, spec);
      break;
    case KeyType::vector:
      check_vector(checked, dimension);
      break;
    case KeyType::flags:
      check_flags(checked, dimension);
      break;
    case KeyType::faces:
      check_faces(checked, spec, dimension);
      break;
    case KeyType::object_list:
      if (!value.is_array()) checked.bad("must be a list of objects");
      break;
    case KeyType::point_list:
      check_point_list(checked, dimension);
      break;
  }
}

// Whether a schema key lies below `schema_path` (which is then a group of keys).
bool is_group(const std::string& schema_path) {
  bool group = false;
  for (const auto& spec : scene_schema())
    if (spec.path.rfind(schema_path + ".", 0) == 0) group = true;
  return group;
}

// Refuses a key the schema does not know, listing the keys known at its level.
[[noreturn]] void fail_unknown_key(const std::string& source, const std::string& key, const std::string& schema_prefix,
                                   const std::string& schema_path) {
  std::string hint;
  for (const auto& spec : scene_schema())
    if (spec.path.rfind(schema_prefix, 0) == 0) {
      const std::string rest = spec.path.substr(schema_prefix.size());
      const std::string head = rest.substr(0, rest.find_first_of(".["));
      if (hint.find(" " + head + ",") == std::string::npos && head.find('[') == std::string::npos)
        hint += " " + head + ",";
    }
  if (!hint.empty()) hint.pop_back();
  if (schema_path == "pressure.incremental")  // the key pressure.scheme replaced
    fail(source, key, "was replaced by pressure.scheme: \"incremental\" for true, \"plain\" for false");
  fail(source, key, "unknown key (known here:" + hint + ")");
}

// Walks an object against the schema below `prefix`, filling defaults into `out`.
void resolve_object(const std::string& source, const json& in, json& out, const std::string& schema_prefix,
                    const std::string& key_prefix, int dimension) {
  if (!in.is_object()) fail(source, key_prefix.empty() ? "" : key_prefix.substr(0, key_prefix.size() - 1),
                            "must be an object, got " + show(in));
  // Unknown keys first, so a typo is reported as such.
  for (const auto& [name, value] : in.items()) {
    const std::string schema_path = schema_prefix + name;
    const std::string key = key_prefix + name;
    const bool known = find_key(schema_path) != nullptr;
    const bool group = is_group(schema_path);
    if (!known && !group) fail_unknown_key(source, key, schema_prefix, schema_path);
    if (group && !known) {
      json& child = out[name];
      if (!child.is_object()) child = json::object();
      resolve_object(source, value, child, schema_path + ".", key + ".", dimension);
    }
  }
  // Then every direct key of this level: check or default.
  for (const auto& spec : scene_schema()) {
    if (spec.path.rfind(schema_prefix, 0) != 0) continue;
    const std::string rest = spec.path.substr(schema_prefix.size());
    if (rest.find_first_of(".[") != std::string::npos) {
      // A group below this level: make sure it exists so that its defaults are filled.
      const std::string head = rest.substr(0, rest.find_first_of(".["));
      if (rest[head.size()] == '.' && !out.contains(head)) {
        out[head] = json::object();
        resolve_object(source, json::object(), out[head], schema_prefix + head + ".", key_prefix + head + ".",
                       dimension);
      }
      continue;
    }
    const std::string key = key_prefix + rest;
    if (in.contains(rest)) {
      check_value(source, key, spec, in.at(rest), dimension);
      if (spec.type == KeyType::object_list) {
        json items = json::array();
        for (std::size_t i = 0; i < in.at(rest).size(); ++i) {
          json item = json::object();
          resolve_object(source, in.at(rest)[i], item, spec.path + "[].", key + "." + std::to_string(i) + ".",
                         dimension);
          items.push_back(item);
        }
        out[rest] = items;
      } else {
        out[rest] = in.at(rest);
      }
    } else if (spec.required) {
      fail(source, key, "is required (" + spec.doc + ")");
    } else if (!spec.default_value.is_null()) {
      out[rest] = spec.default_value;
    }
  }
}

std::vector<double> vec(const json& v) { return v.get<std::vector<double>>(); }

}  // namespace

// In 3D a casting is its cross-section in the x-z plane (z up) extruded along y, over a domain
// periodic in y: a slice of a long beam, the cut-out a cylinder along the beam. This is that
// cross-section as a 2D scene's shapes.
json detail::cross_section(const json& s) {
  auto xz = [](const json& v) { return json::array({v[0], v[2]}); };
  json p = s;
  p["domain"]["min"] = xz(s["domain"]["min"]);
  p["domain"]["max"] = xz(s["domain"]["max"]);
  for (auto& m : p["moulds"]) {
    m["min"] = xz(m["min"]);
    m["size"] = xz(m["size"]);
  }
  for (auto& h : p["hoppers"]) h["outlet_centre"] = xz(h["outlet_centre"]);
  for (auto& c : p["cutouts"]) c["centre"] = xz(c["centre"]);
  return p;
}

namespace {

using detail::cross_section;

// Fibres must be resolvable: thinner than a particle, longer than the kernel support (so the two
// ends of a fibre are never neighbours of each other, paper section 3), shorter than any mould.
void check_fibres(const std::string& source, const json& s, int d, double r0, double support) {
  const json& f = s["fibres"];
  if (f["count"].get<int>() == 0 && f["volume_fraction"].get<double>() == 0.0) return;
  const double length = f["length"], diameter = f["diameter"];
  if (diameter > r0)
    fail(source, "fibres.diameter", "value " + show(f["diameter"]) + " m is larger than the particle spacing r0 = " + show(r0) +
                                        " m: a fibre end would be wider than the particle that carries it");
  if (length <= support)
    fail(source, "fibres.length", "value " + show(f["length"]) + " m is not longer than the kernel support 2h = " +
                                      show(support) + " m: the two ends of a fibre would be neighbours (refine r0 or lower kernel.h_over_r0)");
  const auto lo = s["domain"]["min"], hi = s["domain"]["max"];
  for (int k = 0; k < d; ++k)
    if (s["domain"]["periodic"][k].get<bool>() && 2.0 * length >= hi[k].get<double>() - lo[k].get<double>())
      fail(source, "fibres.length", "value " + show(f["length"]) + " m is not shorter than half the periodic length " +
                                        show(hi[k].get<double>() - lo[k].get<double>()) + " m of axis " + std::to_string(k));
  for (std::size_t i = 0; i < s["moulds"].size(); ++i) {
    const auto size = s["moulds"][i]["size"];
    double smallest = 1e300;
    for (int k = 0; k < d; ++k)
      if (!(d == 3 && k == 1)) smallest = std::min(smallest, size[k].get<double>());
    if (length >= smallest)
      fail(source, "fibres.length", "value " + show(f["length"]) + " m is longer than moulds." + std::to_string(i) +
                                        " (" + show(size) + " m): the fibres would not fit in it");
  }
}

void check_shapes(const std::string& source, const json& s, double r0, double support, const std::vector<double>& lo,
                  const std::vector<double>& hi);

// The casting's shapes: names, a simple polygon for each polygon wall, the 3D cross-section's
// rules, and the checks of the shapes against each other and the domain (check_shapes).
void check_casting(const std::string& source, json& s, int d, double r0, double support, const std::vector<double>& lo,
                   const std::vector<double>& hi) {
  const char* lists[] = {"moulds", "hoppers", "cutouts", "polygons"};
  const char* singular[] = {"mould", "hopper", "cutout", "polygon"};
  for (int l = 0; l < 4; ++l)
    for (std::size_t i = 0; i < s[lists[l]].size(); ++i) {
      json& item = s[lists[l]][i];
      if (item["name"].get<std::string>().empty()) item["name"] = singular[l] + std::to_string(i);
    }
  for (std::size_t i = 0; i < s["polygons"].size() && d == 2; ++i) {
    std::vector<Vec<2>> vertices;
    for (const auto& x : s["polygons"][i]["vertices"]) vertices.push_back(Vec<2>(x[0].get<double>(), x[1].get<double>()));
    try {
      geometry::Solid2D().add(vertices);
    } catch (const std::invalid_argument& error) {
      fail(source, "polygons." + std::to_string(i) + ".vertices", error.what());
    }
  }
  const bool any = !s["moulds"].empty() || !s["hoppers"].empty() || !s["cutouts"].empty() || !s["polygons"].empty();
  if (d == 2 || !any) return check_shapes(source, s, r0, support, lo, hi);
  if (!s["polygons"].empty())
    fail(source, "polygons.0", "polygons are 2D walls; a 3D wall of your own shape is a closed triangle mesh (key meshes)");
  const std::string what = "in 3D a casting is its x-z cross-section extruded along y, so the domain must be periodic in y";
  if (!s["domain"]["periodic"][1].get<bool>()) fail(source, "domain.periodic", what);
  for (std::size_t i = 0; i < s["moulds"].size(); ++i) {
    const auto a = vec(s["moulds"][i]["min"]), size = vec(s["moulds"][i]["size"]);
    if (std::abs(a[1] - lo[1]) > 1e-9 || std::abs(size[1] - (hi[1] - lo[1])) > 1e-9)
      fail(source, "moulds." + std::to_string(i) + ".size",
           "the mould must span the periodic length: min[1] = domain.min[1] and size[1] = " + show(hi[1] - lo[1]) + " m (" +
               what + ")");
  }
  const json p = cross_section(s);
  check_shapes(source, p, r0, support, {lo[0], lo[2]}, {hi[0], hi[2]});
}

// Meshes: 3D only, readable, closed, and inside the domain except along periodic axes. A relative
// file name is taken from the scene file's folder and stored absolute in the resolved scene.
void check_meshes(const std::string& source, json& s, int d, const std::vector<double>& lo, const std::vector<double>& hi) {
  json& meshes = s["meshes"];
  if (meshes.empty()) return;
  if (d == 2) fail(source, "meshes.0", "meshes are 3D walls; a 2D wall of your own shape is a polygon (key polygons)");
  const auto periodic = s["domain"]["periodic"].get<std::vector<bool>>();
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    json& m = meshes[i];
    const std::string key = "meshes." + std::to_string(i);
    if (m["name"].get<std::string>().empty()) m["name"] = "mesh" + std::to_string(i);
    if (!m.contains("translate")) m["translate"] = std::vector<double>(3, 0.0);
    std::filesystem::path file = m["file"].get<std::string>();
    if (file.is_relative()) file = std::filesystem::path(source).parent_path() / file;
    m["file"] = std::filesystem::absolute(file).lexically_normal().string();
    const auto t = vec(m["translate"]);
    geometry::Solid3D solid;
    try {
      solid = geometry::Solid3D::read(m["file"], m["scale"], Vec<3>(t[0], t[1], t[2]));
    } catch (const std::invalid_argument& error) {
      fail(source, key + ".file", error.what());
    }
    const auto [box_lo, box_hi] = solid.bounding_box();
    for (int k = 0; k < 3; ++k)
      if (!periodic[k] && (box_lo[k] < lo[k] - 1e-12 || box_hi[k] > hi[k] + 1e-12))
        fail(source, key, "mesh '" + m["name"].get<std::string>() + "' spans " + show(box_lo[k]) + " - " + show(box_hi[k]) +
                              " m along axis " + std::to_string(k) + " (after scale and translate), outside the domain " +
                              show(lo[k]) + " - " + show(hi[k]) + " m; only along a periodic axis may it reach beyond");
  }
}

void check_shapes(const std::string& source, const json& s, double r0, double support, const std::vector<double>& lo,
                  const std::vector<double>& hi) {
  const double t = geometry::casting_wall_thickness(r0, geometry::layers_for_support(support, r0));
  auto inside_domain = [&](double x0, double y0, double x1, double y1) {
    return x0 >= lo[0] - 1e-12 && y0 >= lo[1] - 1e-12 && x1 <= hi[0] + 1e-12 && y1 <= hi[1] + 1e-12;
  };
  const std::string extent = " (walls " + show(t) + " m thick included) lies outside the domain " + show(s["domain"]["min"]) +
                             " - " + show(s["domain"]["max"]);
  for (std::size_t i = 0; i < s["moulds"].size(); ++i) {
    const json& m = s["moulds"][i];
    const auto a = vec(m["min"]), size = vec(m["size"]);
    const std::string key = "moulds." + std::to_string(i);
    if (!(size[0] > 0 && size[1] > 0)) fail(source, key + ".size", "value " + show(m["size"]) + " must be positive");
    if (size[0] < 3 * r0 || size[1] < 3 * r0)
      fail(source, key + ".size", "value " + show(m["size"]) + " is less than 3 r0 = " + show(3 * r0) + " m across");
    if (!inside_domain(a[0] - t, a[1] - t, a[0] + size[0] + t, a[1] + size[1]))
      fail(source, key, "mould '" + m["name"].get<std::string>() + "'" + extent);
  }
  for (std::size_t i = 0; i < s["cutouts"].size(); ++i) {
    const json& c = s["cutouts"][i];
    const auto centre = vec(c["centre"]);
    const double radius = c["radius"];
    const std::string key = "cutouts." + std::to_string(i);
    for (const auto& m : s["moulds"]) {
      const auto a = vec(m["min"]), size = vec(m["size"]);
      const bool centre_inside = centre[0] > a[0] && centre[0] < a[0] + size[0] && centre[1] > a[1] && centre[1] < a[1] + size[1];
      if (centre_inside && (centre[0] - radius < a[0] || centre[0] + radius > a[0] + size[0] || centre[1] - radius < a[1] ||
                            centre[1] + radius > a[1] + size[1]))
        fail(source, key + ".radius", "value " + show(c["radius"]) + " makes the cut-out reach outside mould '" +
                                          m["name"].get<std::string>() + "' (cavity " + show(m["min"]) + " + " + show(m["size"]) + ")");
    }
    if (!inside_domain(centre[0] - radius, centre[1] - radius, centre[0] + radius, centre[1] + radius))
      fail(source, key, "cut-out '" + c["name"].get<std::string>() + "' lies outside the domain");
  }
  for (std::size_t i = 0; i < s["hoppers"].size(); ++i) {
    const json& h = s["hoppers"][i];
    const std::string key = "hoppers." + std::to_string(i);
    const double outlet = h["outlet_width"], top = h["top_width"], height = h["height"];
    if (outlet < 3 * r0)
      fail(source, key + ".outlet_width", "value " + show(h["outlet_width"]) + " is narrower than 3 r0 = " + show(3 * r0) +
                                              " m: the mix could not pass the outlet");
    if (top < outlet)
      fail(source, key + ".top_width", "value " + show(h["top_width"]) + " is less than outlet_width " + show(h["outlet_width"]));
    if (h["fill_height"].get<double>() > height)
      fail(source, key + ".fill_height", "value " + show(h["fill_height"]) + " is above the hopper's height " + show(h["height"]));
    const auto c = vec(h["outlet_centre"]);
    if (!inside_domain(c[0] - 0.5 * top - t, c[1] - t, c[0] + 0.5 * top + t, c[1] + height))
      fail(source, key, "hopper '" + h["name"].get<std::string>() + "'" + extent);
  }
}

// Defaults that depend on the dimension or on other keys.
void fill_derived_defaults(json& s, int d) {
  if (!s.contains("gravity")) {
    json g = json::array();
    for (int k = 0; k < d; ++k) g.push_back(k == d - 1 ? -9.81 : 0.0);
    s["gravity"] = g;
  }
  if (!s["domain"].contains("periodic")) s["domain"]["periodic"] = std::vector<bool>(d, false);
  for (std::size_t i = 0; i < s["walls"].size(); ++i) {
    json& w = s["walls"][i];
    if (w["name"].get<std::string>().empty()) w["name"] = "wall" + std::to_string(i);
    if (!w.contains("velocity")) w["velocity"] = std::vector<double>(d, 0.0);
  }
  for (auto& f : s["fluid"])
    if (!f.contains("velocity")) f["velocity"] = std::vector<double>(d, 0.0);
  if (s["output"]["interval"].get<double>() == 0.0) s["output"]["interval"] = s["time"]["end"].get<double>() / 50.0;
  for (std::size_t i = 0; i < s["postprocess"]["sections"].size(); ++i) {
    json& section = s["postprocess"]["sections"][i];
    if (section["name"].get<std::string>().empty()) section["name"] = "section" + std::to_string(i);
  }
}

// The particle count r0 gives, and each axis of the domain (periodic ones a whole number of r0
// and at least two kernel supports long).
void check_domain(const std::string& source, const json& s, int d, double r0, double support) {
  const auto lo = vec(s["domain"]["min"]), hi = vec(s["domain"]["max"]);
  const auto periodic = s["domain"]["periodic"].get<std::vector<bool>>();
  double cells = 1.0;
  for (int k = 0; k < d; ++k) cells *= std::max(hi[k] - lo[k], 0.0) / r0;
  const double most = s["resolution"]["max_particles"].get<double>();
  if (cells > most)
    fail(source, "resolution.r0", "value " + show(s["resolution"]["r0"]) + " m gives up to " + show(cells) +
                                      " particles over the domain, above resolution.max_particles = " + show(most));
  for (int k = 0; k < d; ++k) {
    if (!(hi[k] > lo[k])) fail(source, "domain.max", "value " + show(s["domain"]["max"]) + " must exceed domain.min " +
                                                        show(s["domain"]["min"]) + " on every axis");
    if (!periodic[k]) continue;
    const double along = (hi[k] - lo[k]) / r0;
    if (std::abs(along - std::round(along)) > 1e-6)
      fail(source, "domain.periodic", "periodic axis " + std::to_string(k) + " has length " + show(hi[k] - lo[k]) +
                                          " m, not a whole number of r0 = " + show(r0) + " m");
    if (hi[k] - lo[k] < 2.0 * support)
      fail(source, "domain.periodic", "periodic axis " + std::to_string(k) + " is shorter than two kernel supports (" +
                                          show(2.0 * support) + " m)");
  }
}

void check_sections(const std::string& source, const json& s) {
  for (std::size_t i = 0; i < s["postprocess"]["sections"].size(); ++i) {
    const json& section = s["postprocess"]["sections"][i];
    double norm = 0.0;
    for (double x : vec(section["normal"])) norm += x * x;
    if (!(norm > 0.0))
      fail(source, "postprocess.sections." + std::to_string(i) + ".normal",
           "value " + show(section["normal"]) + " must not be the zero vector");
  }
}

// A wall's condition needs its own parameters > 0 (sim/wall_condition.hpp), and a parameter that
// it does not take must stay 0: it would be ignored. wall_slip() makes the same checks for sim/;
// these name the scene's key.
void check_wall_conditions(const std::string& source, const json& s) {
  for (const char* list : {"walls", "moulds", "hoppers", "cutouts", "polygons", "meshes"})
    for (std::size_t i = 0; i < s[list].size(); ++i) {
      const json& w = s[list][i];
      const std::string prefix = std::string(list) + "." + std::to_string(i) + ".";
      const std::string condition = w["condition"];
      const WallConditionEntry* entry = find_wall_condition(condition);
      for (const auto& shared : wall_condition_parameters()) {
        const std::string& name = shared.parameter.name;
        const bool taken = std::any_of(entry->parameters.begin(), entry->parameters.end(), [&](const auto& p) { return p.name == name; });
        const double value = w[name].get<double>();
        if (taken && !(value > 0.0))
          fail(source, prefix + name, "value " + show(w[name]) + " must be > 0 for a " + condition + " wall");
        if (!taken && value != 0.0)
          fail(source, prefix + "condition", "value " + show(w["condition"]) + " contradicts " + prefix + name + " = " +
                                                 show(w[name]) + ": that condition has no " + name + "; choose one that takes it (" +
                                                 shared.takers_list() + ")");
      }
    }
}

// Each fluid block holds at least a particle along every axis, inside the domain.
void check_fluid_blocks(const std::string& source, const json& s, int d, double r0) {
  if (s["fluid"].empty() && s["hoppers"].empty())
    fail(source, "fluid", "needs at least one fluid block (or a hopper that holds the mix)");
  const auto lo = vec(s["domain"]["min"]), hi = vec(s["domain"]["max"]);
  for (std::size_t i = 0; i < s["fluid"].size(); ++i) {
    const std::string key = "fluid." + std::to_string(i);
    const json& f = s["fluid"][i];
    const auto bl = vec(f["min"]), bh = vec(f["max"]);
    for (int k = 0; k < d; ++k) {
      if (!(bh[k] > bl[k]))
        fail(source, key + ".max", "value " + show(f["max"]) + " must exceed " + key + ".min " + show(f["min"]) +
                                       " on every axis (the block is empty)");
      if (bh[k] - bl[k] < r0 * (1.0 - 1e-9))
        fail(source, key, "block is thinner than one particle spacing r0 = " + show(r0) + " m along axis " +
                              std::to_string(k) + " (it would hold no particle)");
      if (bl[k] < lo[k] - 1e-12 || bh[k] > hi[k] + 1e-12)
        fail(source, key, "block " + show(f["min"]) + " - " + show(f["max"]) + " lies outside the domain " +
                              show(s["domain"]["min"]) + " - " + show(s["domain"]["max"]));
    }
  }
}

// Each inclusion lies inside the domain (so not across a periodic boundary: its shape is recorded
// without images), and across a periodic axis it is narrower than half the period (its members
// are taken as the nearest images of one another); that it lies in the mix, clear of walls,
// seeding checks.
void check_inclusions(const std::string& source, const json& s, int d) {
  const auto lo = vec(s["domain"]["min"]), hi = vec(s["domain"]["max"]);
  const auto periodic = s["domain"]["periodic"].get<std::vector<bool>>();
  for (std::size_t i = 0; i < s["inclusions"].size(); ++i) {
    const json& body = s["inclusions"][i];
    const std::string key = "inclusions." + std::to_string(i);
    const auto c = vec(body["centre"]);
    const double r = body["radius"];
    for (int k = 0; k < d; ++k)
      if (c[k] - r < lo[k] || c[k] + r > hi[k])
        fail(source, key, "the ball of radius " + show(body["radius"]) + " m about " + show(body["centre"]) +
                              " reaches out of the domain " + show(s["domain"]["min"]) + " - " + show(s["domain"]["max"]));
    for (int k = 0; k < d; ++k)
      if (periodic[k] && 4.0 * r >= hi[k] - lo[k])
        fail(source, key + ".radius", "value " + show(body["radius"]) + " m is not below a quarter of the periodic length " +
                                          show(hi[k] - lo[k]) + " m along axis " + std::to_string(k));
  }
}

// A box wall is not empty, and its faces across a periodic axis are open.
void check_box_walls(const std::string& source, const json& s, int d) {
  const auto periodic = s["domain"]["periodic"].get<std::vector<bool>>();
  for (std::size_t i = 0; i < s["walls"].size(); ++i) {
    const json& w = s["walls"][i];
    const std::string key = "walls." + std::to_string(i);
    const auto wl = vec(w["min"]), wh = vec(w["max"]);
    const auto open = w["open"].get<std::vector<std::string>>();
    for (int k = 0; k < d; ++k) {
      if (!(wh[k] > wl[k])) fail(source, key + ".max", "value " + show(w["max"]) + " must exceed " + key + ".min " + show(w["min"]));
      if (!periodic[k]) continue;
      const std::string a = geometry::face_name(2 * k), b = geometry::face_name(2 * k + 1);
      const bool both_open = std::find(open.begin(), open.end(), a) != open.end() && std::find(open.begin(), open.end(), b) != open.end();
      if (!both_open)
        fail(source, key + ".open", "axis " + std::to_string(k) + " is periodic, so faces " + a + " and " + b + " of wall '" +
                                        w["name"].get<std::string>() + "' must be open");
    }
  }
}

// The law takes every parameter that is not neutral (a newtonian model with tau0 > 0 is a
// contradiction, not a choice), and an explicit viscous step (time_step's viscous limit, with the
// largest viscosity of the law itself: Rheology::max_viscosity) reaches time.end in a sane number
// of steps.
void check_material(const std::string& source, const json& s) {
  const auto& m = s["material"];
  const std::string law = detail::rheology_law_name(m);
  const RheologyLawEntry* entry = find_rheology_law(law);
  if (!entry) fail(source, "material.model", "value " + show(m["model"]) + ": no rheology law '" + law + "'");
  const auto& takes = entry->parameters;
  for (const auto& p : takes)
    if (!p.default_value && (!m.contains(p.name) || m[p.name].is_null()))
      fail(source, "material." + p.name, "is required by material.model " + show(m["model"]) + " (law " + law + ")");
  for (const auto& shared : rheology_law_parameters()) {
    const LawParameter& p = shared.parameter;
    const bool taken = std::any_of(takes.begin(), takes.end(), [&](const LawParameter& t) { return t.name == p.name; });
    if (!taken && p.neutral_value && m[p.name].get<double>() != *p.neutral_value)
      fail(source, "material.model", "value " + show(m["model"]) + " (law " + law + ") contradicts material." + p.name + " = " +
                                         show(m[p.name]) + ": that law has no " + p.name + " (" + show(*p.neutral_value) +
                                         " would be the same law); choose a law that takes it");
  }
  // The yield formulation says which mixes it takes (sim/yield_formulation.hpp).
  const std::string yield = s["viscosity"]["yield"];
  if (const YieldFormulationEntry* formulation = find_yield_formulation(yield)) {
    const std::string why = formulation->refusal(detail::rheology(m));
    if (!why.empty()) fail(source, "viscosity.yield", "value " + show(s["viscosity"]["yield"]) + " " + why);
    if (formulation->exact && s["viscosity"]["scheme"] == "explicit")
      fail(source, "viscosity.scheme", "value \"explicit\" cannot take viscosity.yield = " + show(s["viscosity"]["yield"]) +
                                       ", whose velocity step is the implicit system; use \"implicit\" or \"auto\"");
  }
  if (s["viscosity"]["scheme"] != "explicit") return;
  const double r0 = s["resolution"]["r0"], mu = detail::rheology(m).max_viscosity();
  const double dt = s["time"]["alpha2"].get<double>() * r0 * r0 * m["density"].get<double>() / mu;
  const double steps = s["time"]["end"].get<double>() / dt;
  if (steps > 1e9)
    fail(source, "viscosity.scheme",
         "value \"explicit\" needs dt <= alpha2 r0^2 rho / mu_max = " + show(dt) + " s (mu_max = " + show(mu) +
             " Pa s, the law's largest viscosity), about " + show(steps) + " steps to time.end; use \"implicit\" or a smaller material.m");
}

// The pressure step's defaults follow the mix (model only what a scene needs): a mix with a yield
// stress must be able to stop, so it takes the arrest scheme (io::arrest_scheme(), docs/validation.md
// "Arrest and volume"): the pressure carried in the predictor, the adaptive gradient and the volume
// relaxation that the corrected gradient needs to stay at rest. A mix without one keeps the paper's
// plain scheme, which the dam break and the channels are validated with, and pays nothing for it.
void fill_pressure_defaults(json& s) {
  json& p = s["pressure"];
  if (p["scheme"] == "auto") p["scheme"] = detail::rheology(s["material"]).yield_stress() > 0.0 ? "carried" : "plain";
  // The incremental scheme solves for the increment with the corrected gradient and no relaxation
  // (the hydrostatic tanks; docs/code-notes.md, "The incremental scheme").
  const auto steps = pressure_scheme_steps(p["scheme"]);
  const bool carried = steps.carries_pressure && !steps.solves_increment;
  if (p["gradient"] == "auto") p["gradient"] = carried ? "adaptive" : "symmetric";
  if (!p.contains("volume_relaxation")) p["volume_relaxation"] = carried ? 0.01 : 0.0;
  if (!p.contains("laplacian_correction_speed")) {
    const bool penalty = s.contains("fibres") && s["fibres"].is_object() && s["fibres"].value("constraint", "") == "penalty";
    p["laplacian_correction_speed"] = penalty ? 0.0 : 0.01;
  }
}

// Each wall is known by its name (a wall condition, a gate, a wall table row), so no two walls may
// share one: box walls, moulds, hoppers, cut-outs, polygons, meshes and the hoppers' gates
// (NAME_gate).
void check_wall_names(const std::string& source, const json& s) {
  std::map<std::string, std::string> taken;  // name -> the key that took it
  const auto take = [&](const std::string& name, const std::string& key, const std::string& what) {
    const auto [first, fresh] = taken.emplace(name, key);
    if (!fresh) fail(source, key, what + " is the name of " + first->second + " too: each wall needs a name of its own");
  };
  for (const char* list : {"walls", "moulds", "hoppers", "cutouts", "polygons", "meshes"})
    for (std::size_t i = 0; i < s[list].size(); ++i) {
      const std::string name = s[list][i]["name"];
      take(name, std::string(list) + "." + std::to_string(i) + ".name", "value \"" + name + "\"");
    }
  for (std::size_t i = 0; i < s["hoppers"].size(); ++i)
    if (s["hoppers"][i]["gate_open_time"].get<double>() > 0.0) {
      const std::string hopper = s["hoppers"][i]["name"];
      take(hopper + "_gate", "hoppers." + std::to_string(i) + ".name",
           "hopper '" + hopper + "' has a gate (gate_open_time > 0), and its name \"" + hopper + "_gate\"");
    }
}

// What the schema cannot check key by key: derived defaults, then the checks that involve several
// keys, in the order a user would fix them.
void finish(const std::string& source, json& s, int d) {
  fill_derived_defaults(s, d);
  const double r0 = s["resolution"]["r0"].get<double>();
  const double support = 2.0 * s["kernel"]["h_over_r0"].get<double>() * r0;
  check_domain(source, s, d, r0, support);
  check_sections(source, s);
  const auto lo = vec(s["domain"]["min"]), hi = vec(s["domain"]["max"]);
  check_casting(source, s, d, r0, support, lo, hi);
  check_meshes(source, s, d, lo, hi);
  check_wall_names(source, s);
  check_fibres(source, s, d, r0, support);
  check_wall_conditions(source, s);
  check_fluid_blocks(source, s, d, r0);
  check_inclusions(source, s, d);
  check_box_walls(source, s, d);
  check_material(source, s);
  fill_pressure_defaults(s);
}

int dimension_of(const std::string& source, const json& raw) {
  if (!raw.is_object()) fail(source, "", "the top level must be a JSON object");
  if (!raw.contains("domain") || !raw["domain"].is_object() || !raw["domain"].contains("min"))
    fail(source, "domain.min", "is required (it sets the dimension: 2 or 3 numbers)");
  const json& lo = raw["domain"]["min"];
  if (!lo.is_array() || (lo.size() != 2 && lo.size() != 3))
    fail(source, "domain.min", "value " + show(lo) + " must be a list of 2 or 3 numbers");
  return static_cast<int>(lo.size());
}

}  // namespace

std::string assignment(const std::string& key, double value) { return key + "=" + json(value).dump(); }

std::string assignment(const std::string& key, const std::vector<double>& vector) { return key + "=" + json(vector).dump(); }

void apply_override(json& scene, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  json value = json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;  // a bare word is a string
  json* node = &scene;
  std::stringstream parts(path);
  std::string part, walked;
  std::vector<std::string> segments;
  while (std::getline(parts, part, '.')) segments.push_back(part);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    if (seg.empty()) throw SceneError("--set '" + assignment + "': empty part in key path '" + path + "'");
    walked += (walked.empty() ? "" : ".") + seg;
    const bool last = i + 1 == segments.size();
    if (node->is_array()) {
      const bool numeric = seg.find_first_not_of("0123456789") == std::string::npos;
      if (!numeric || std::stoul(seg) >= node->size())
        throw SceneError("scene '" + source + "': --set '" + assignment + "': '" + walked +
                         "' is not an item of a list of " + std::to_string(node->size()));
      node = &(*node)[std::stoul(seg)];
    } else {
      if (!node->is_object()) *node = json::object();
      node = &(*node)[seg];
    }
    if (last) *node = value;
  }
}

namespace {
Scene parse(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  json raw = json::parse(text, nullptr, false);
  if (raw.is_discarded()) {
    // Parse again with exceptions to get the position of the error.
    try {
      raw = json::parse(text);
    } catch (const json::parse_error& e) {
      throw SceneError("scene '" + source + "': invalid JSON: " + e.what());
    }
  }
  for (const auto& o : overrides) apply_override(raw, o, source);
  Scene scene;
  scene.source = source;
  scene.dimension = dimension_of(source, raw);
  json resolved = json::object();
  resolve_object(source, raw, resolved, "", "", scene.dimension);
  finish(source, resolved, scene.dimension);
  scene.name = resolved["name"].get<std::string>();
  if (scene.name.empty()) {
    scene.name = std::filesystem::path(source).stem().string();
    resolved["name"] = scene.name;
  }
  scene.resolved = resolved;
  return scene;
}

std::string read_scene_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene '" + path + "': cannot open the file (" +
                            (std::filesystem::exists(path) ? "not readable" : "no such file") + ")");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}
}  // namespace

Scene parse_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  return parse(text, source, overrides);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse(read_scene_text(path), path, overrides);
}

}  // namespace fibresph::io
