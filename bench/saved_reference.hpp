#pragma once
// A case's reference saved as a small JSON file (bench/references/), so that a reference that takes
// hours of stepping (4x the particles of the finest level) is run once, committed with the scene it
// was run for and what it cost, and read back by every later bench run: `--save-references DIR`
// writes one, `--reference-run FILE` reads one. The file holds the case's own measures (the
// casting: fill fraction after every step and <|e_x|> at the end; the peers' dam break: the front's
// arrival time and the run-up), not particles.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "measurement.hpp"

namespace fibresph::bench {

// JSON pointers of the keys where a reference run's resolved scene differs from the one the bench
// expects, leaving out the two solvers and their tolerances where the reference's are as tight or
// tighter (they change how exactly the same equations are solved, not the reference's physics)
// and keys newer than the reference (the bench's scene has them, a reference saved before they
// existed does not: it ran without them).
std::vector<std::string> differing_scene_keys(const nlohmann::json& run, const nlohmann::json& expected);

// Throws std::runtime_error naming `source` and the keys when the scenes differ in more than the solvers.
void check_reference_scene(const std::string& source, const nlohmann::json& run, const nlohmann::json& expected);

struct SavedReference {
  std::string case_name;
  nlohmann::json scene;    // the reference run's resolved scene
  Measurement cost;        // its row: particles, steps, wall time, iterations, threads, note
  nlohmann::json result;   // the case's measures
  std::string provenance;  // commit, machine and date of the bench run that saved it
};

// Writes `reference` to `file` atomically.
void save_reference(const std::filesystem::path& file, const SavedReference& reference);

// Reads a saved reference of `case_name` for the scene `expected` (resolved). Throws
// std::runtime_error naming the file and what is wrong: unreadable or not a saved reference,
// saved for another case, or for a scene that differs in more than the solvers.
SavedReference load_reference(const std::filesystem::path& file, const std::string& case_name,
                              const nlohmann::json& expected);

// The case a reference source is for: the "case" of a saved reference file, "casting" for a run
// folder (the only case whose reference is a `fibresph run`). Throws when it is neither.
std::string reference_case(const std::filesystem::path& source);

// The file name --save-references gives a case's reference: <case>_r0_<r0 in mm>mm.json.
std::string reference_file_name(const std::string& case_name, double r0);

}  // namespace fibresph::bench
