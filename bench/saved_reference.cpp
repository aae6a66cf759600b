#include "saved_reference.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace fibresph::bench {

namespace fs = std::filesystem;

namespace {

constexpr int format_version = 1;

// NaN (peak memory not recorded) has no JSON literal: it is written as null.
nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }
double number_or_nan(const nlohmann::json& value) { return value.is_null() ? std::nan("") : value.get<double>(); }

nlohmann::json cost_json(const Measurement& m) {
  return {{"particles", m.particles},
          {"steps", m.steps},
          {"simulated", m.simulated},
          {"mean_dt", m.mean_dt},
          {"wall_seconds", m.wall_seconds},
          {"particle_steps_per_second", m.particle_steps_per_second},
          {"ppe_iterations_per_step", m.ppe_iterations_per_step},
          {"viscous_iterations_per_step", m.viscous_iterations_per_step},
          {"peak_memory_mb", number_or_null(m.peak_memory_mb)},
          {"threads", m.threads},
          {"note", m.note}};
}

void read_cost(const nlohmann::json& j, Measurement& m) {
  m.particles = j.at("particles").get<int>();
  m.steps = j.at("steps").get<long>();
  m.simulated = j.at("simulated").get<double>();
  m.mean_dt = j.at("mean_dt").get<double>();
  m.wall_seconds = j.at("wall_seconds").get<double>();
  m.particle_steps_per_second = j.at("particle_steps_per_second").get<double>();
  m.ppe_iterations_per_step = j.at("ppe_iterations_per_step").get<double>();
  m.viscous_iterations_per_step = j.at("viscous_iterations_per_step").get<double>();
  m.peak_memory_mb = number_or_nan(j.at("peak_memory_mb"));
  m.threads = j.at("threads").get<int>();
  m.note = j.at("note").get<std::string>();
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("reference '" + file.string() + "' cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("reference '" + file.string() + "' is not JSON: " + e.what());
  }
}

}  // namespace

std::vector<std::string> differing_scene_keys(const nlohmann::json& run, const nlohmann::json& expected) {
  std::vector<std::string> keys;
  for (const auto& change : nlohmann::json::diff(expected, run)) {
    const std::string key = change.at("path").get<std::string>();
    if (key == "/pressure/solver" || key == "/viscosity/solver") continue;
    // A solver tolerance as tight as the one asked for, or tighter: the same answer, closer
    // (the defaults' tolerances have loosened since a reference was saved).
    if ((key == "/pressure/tolerance" || key == "/viscosity/tolerance") && change.at("op") == "replace" &&
        change.at("value").get<double>() <= expected.at(nlohmann::json::json_pointer(key)).get<double>())
      continue;
    // A key the reference's program did not have yet (the schema grew since it was saved): the
    // run takes its default, the reference ran without it.
    if (change.at("op") == "remove") continue;
    keys.push_back(key);
  }
  return keys;
}

void check_reference_scene(const std::string& source, const nlohmann::json& run, const nlohmann::json& expected) {
  const auto keys = differing_scene_keys(run, expected);
  if (keys.empty()) return;
  std::string list;
  for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
  throw std::runtime_error("reference run '" + source + "' differs from the reference's scene in " + list +
                           " (only pressure.solver and viscosity.solver may differ, and the solvers' tolerances where the reference's are tighter; resolution.r0 must be the reference's, " +
                           expected["resolution"]["r0"].dump() + " m)");
}

void save_reference(const fs::path& file, const SavedReference& reference) {
  const nlohmann::json j = {{"fibresph_bench_reference", format_version},
                            {"case", reference.case_name},
                            {"provenance", reference.provenance},
                            {"cost", cost_json(reference.cost)},
                            {"result", reference.result},
                            {"scene", reference.scene}};
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  io::write_text_atomically(file, j.dump(1) + "\n");
}

SavedReference load_reference(const fs::path& file, const std::string& case_name, const nlohmann::json& expected) {
  const nlohmann::json j = read_json(file);
  if (!j.is_object() || !j.contains("fibresph_bench_reference"))
    throw std::runtime_error("reference '" + file.string() + "' is not a saved reference (no key fibresph_bench_reference)");
  if (j["fibresph_bench_reference"] != format_version)
    throw std::runtime_error("reference '" + file.string() + "': fibresph_bench_reference = " +
                             j["fibresph_bench_reference"].dump() + ", this bench reads " + std::to_string(format_version));
  SavedReference reference;
  try {
    reference.case_name = j.at("case").get<std::string>();
    reference.provenance = j.at("provenance").get<std::string>();
    reference.scene = j.at("scene");
    reference.result = j.at("result");
    read_cost(j.at("cost"), reference.cost);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("reference '" + file.string() + "' is incomplete: " + e.what());
  }
  if (reference.case_name != case_name)
    throw std::runtime_error("reference '" + file.string() + "' is for case '" + reference.case_name + "', not '" +
                             case_name + "'");
  check_reference_scene(file.string(), reference.scene, expected);
  return reference;
}

std::string reference_case(const fs::path& source) {
  if (fs::is_directory(source)) return "casting";
  if (!fs::is_regular_file(source))
    throw std::runtime_error("reference '" + source.string() +
                             "' is neither a run folder nor a saved reference file (it does not exist)");
  const nlohmann::json j = read_json(source);
  if (!j.is_object() || !j.contains("case") || !j["case"].is_string())
    throw std::runtime_error("reference '" + source.string() + "' is not a saved reference (no key case)");
  return j["case"].get<std::string>();
}

std::string reference_file_name(const std::string& case_name, double r0) {
  char mm[32];
  std::snprintf(mm, sizeof mm, "%.4g", 1e3 * r0);
  return case_name + "_r0_" + mm + "mm.json";
}

}  // namespace fibresph::bench
