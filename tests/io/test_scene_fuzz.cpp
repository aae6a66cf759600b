// The scene parser and validator under mutated input (issue 7's fuzz target, as a GoogleTest
// driver: libFuzzer needs clang, which the Debian set-up does not install). Each example scene is
// mutated deterministically (seeded): keys deleted, values replaced by values of other types and
// sizes, unknown keys added, lists emptied or doubled, the text truncated or bytes flipped. Every
// mutant goes the whole road to a case (load, typed settings, seeding: io::check_case), and must
// either get there or be refused with a SceneError whose message names the file and the
// key (or the JSON error); anything else (another exception, a crash, a hang that the ctest
// timeout catches) fails. Bounded by FIBRESPH_FUZZ_ITERATIONS (default 400) and
// FIBRESPH_FUZZ_SECONDS (default 40).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "io/case.hpp"
#include "io/scene.hpp"

namespace fibresph::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  const fs::path examples = fs::path(FIBRESPH_SOURCE_DIR) / "examples";
  for (const auto& dir : {examples, examples / "paper"})
    for (const auto& entry : fs::directory_iterator(dir))
      // The mesh scene seeds 16k particles from CGAL in seconds: left out to keep the budget for mutants.
      if (entry.path().extension() == ".json" && entry.path().stem() != "mesh_mould_3d") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

json random_value(std::mt19937_64& random) {
  static const std::vector<json> values{
      json(), json(true), json(false), json(0), json(-1), json(1), json(-1e-300), json(1e308), json(-1e308),
      json(2147483648LL), json(0.5), json("x"), json(""), json("no_slip"), json(std::string(300, 'z')),
      json::array(), json::array({1, 2}), json::array({1, 2, 3}), json::array({"a", nullptr}), json::object(),
      json::object({{"unknown", 1}}), json::array({json::object()})};
  return values[random() % values.size()];
}

// All paths to values in the tree.
void collect(const json& j, std::vector<json::json_pointer>& paths, const json::json_pointer& at) {
  paths.push_back(at);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) collect(it.value(), paths, at / it.key());
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) collect(j[i], paths, at / i);
}

std::string mutate(const std::string& text, std::mt19937_64& random) {
  const int kind = static_cast<int>(random() % 10);
  if (kind == 0) return text.substr(0, random() % (text.size() + 1));  // truncated
  if (kind == 1) {                                                      // a byte flipped
    std::string t = text;
    t[random() % t.size()] ^= static_cast<char>(1 << (random() % 7));
    return t;
  }
  json scene = json::parse(text);
  const int rounds = 1 + static_cast<int>(random() % 3);
  for (int r = 0; r < rounds; ++r) {
    std::vector<json::json_pointer> paths;
    collect(scene, paths, json::json_pointer());
    const auto& path = paths[random() % paths.size()];
    json& node = scene[path];
    switch (random() % 6) {
      case 0:  // delete it
        if (!path.empty()) {
          json& parent = scene[path.parent_pointer()];
          if (parent.is_object()) parent.erase(path.back());
          else if (parent.is_array() && !parent.empty()) parent.erase(parent.size() - 1);
        }
        break;
      case 1: node = random_value(random); break;
      case 2:  // an unknown key
        if (node.is_object()) node["fuzz_" + std::to_string(random() % 100)] = random_value(random);
        break;
      case 3:  // a list emptied or doubled
        if (node.is_array()) {
          if (random() % 2) node = json::array();
          else if (!node.empty()) node.push_back(node.front());
        }
        break;
      case 4:  // a number scaled by orders of magnitude, or its sign flipped
        if (node.is_number()) {
          const double factors[] = {-1.0, 0.0, 1e-6, 1e6, 1e-300, 3.0};
          node = node.get<double>() * factors[random() % 6];
        }
        break;
      default:  // the type swapped: number <-> string
        if (node.is_number()) node = std::to_string(node.get<double>());
        else if (node.is_string()) node = 1.0;
        break;
    }
  }
  // Coarse enough that a mutant that loads seeds quickly.
  if (scene.is_object() && scene.contains("resolution") && scene["resolution"].is_object())
    scene["resolution"]["max_particles"] = 300000;
  return scene.dump();
}

TEST(SceneFuzz, MutatedScenesLoadOrAreRefusedByName) {
  const char* iterations_env = std::getenv("FIBRESPH_FUZZ_ITERATIONS");
  const char* seconds_env = std::getenv("FIBRESPH_FUZZ_SECONDS");
  const long iterations = iterations_env ? std::atol(iterations_env) : 400;
  const double seconds = seconds_env ? std::atof(seconds_env) : 40.0;
  const auto files = corpus();
  ASSERT_GE(files.size(), 10u);
  std::vector<std::string> texts;
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    texts.push_back(s.str());
  }
  std::mt19937_64 random(20261216);
  const auto start = std::chrono::steady_clock::now();
  long loaded = 0, refused = 0, done = 0;
  for (; done < iterations; ++done) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) break;
    const std::size_t pick = random() % files.size();
    const std::string mutant = mutate(texts[pick], random);
    const std::string source = files[pick].string();
    try {
      check_case(parse_scene(mutant, source));
      ++loaded;
    } catch (const SceneError& error) {
      ++refused;
      const std::string message = error.what();
      EXPECT_NE(message.find("scene '" + source + "'"), std::string::npos) << message;
      const bool named = message.find("key '") != std::string::npos || message.find("invalid JSON") != std::string::npos ||
                         message.find("the top level must be a JSON object") != std::string::npos;
      EXPECT_TRUE(named) << "refusal names no key: " << message << "\nmutant: " << mutant.substr(0, 2000);
    } catch (const std::exception& error) {
      ADD_FAILURE() << "not a SceneError (" << typeid(error).name() << "): " << error.what()
                    << "\nmutant of " << source << ": " << mutant.substr(0, 2000);
    }
  }
  RecordProperty("mutants", static_cast<int>(done));
  RecordProperty("loaded", static_cast<int>(loaded));
  RecordProperty("refused", static_cast<int>(refused));
  std::printf("fuzz: %ld mutants, %ld loaded, %ld refused\n", done, loaded, refused);
  EXPECT_GT(refused, 0);
  EXPECT_GT(done, 50);
}

}  // namespace
}  // namespace fibresph::io
