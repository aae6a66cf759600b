// fibresph-bench: the speed-against-error suite of issue 6 (not a test; no timing is asserted).
// For each case it sweeps resolution levels a factor 2 apart in r0 and solver variants, at each
// thread count asked for, and prints a line per run; at the end it writes every run as CSV, a PNG
// per case of error against wall time, and (with --markdown) the tables into docs/benchmarks.md.
//
//   fibresph-bench [--cases NAME,...] [--variants NAME,...] [--threads N,...] [--smallest]
//                  [--explicit-steps N] [--levels R0,...] [--reference R0] [--reference-run PATH]...
//                  [--wait-for-reference] [--casting-scene FILE] [--save-references DIR]
//                  [--csv FILE] [--plots PREFIX] [--markdown FILE] [--list]
// --levels and --reference set the r0 of the cases swept in r0 (dam_break, casting, peer_dam_break, scaling).
// --reference-run PATH takes a case's reference instead of running it: from a saved reference file
// (bench/references/, written by --save-references DIR) of the case it names, or for the casting
// from a finished `fibresph run` folder of its scene at the reference r0 (run, and resumed if need
// be, outside the bench). Repeat it for several cases. --wait-for-reference lets that folder's run
// still be running: the casting's sweep goes first, then the bench waits for the run to finish.
// --casting-scene FILE: the casting case's scene (default examples/paper/square_gap50_uhpscc1.json).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_cases.hpp"
#include "sim/linear_solver.hpp"
#include "bench_report.hpp"
#include "saved_reference.hpp"
#include "postproc/private_x_server.hpp"

using namespace fibresph;

namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  for (std::size_t start = 0, comma; start <= list.size(); start = comma + 1) {
    comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    if (comma > start) items.push_back(list.substr(start, comma - start));
  }
  return items;
}

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr,
               "fibresph-bench: %s\n"
               "usage: fibresph-bench [--cases NAME,...] [--variants NAME,...] [--threads N,...] [--smallest]\n"
               "                      [--explicit-steps N] [--levels R0,...] [--reference R0] [--reference-run PATH]...\n"
               "                      [--wait-for-reference] [--casting-scene FILE] [--save-references DIR]\n"
               "                      [--csv FILE] [--plots PREFIX] [--markdown FILE] [--list]\n",
               problem.c_str());
  std::exit(2);
}

double positive_number(const std::string& text, const std::string& option) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && value > 0.0 && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  usage(option + " needs positive numbers, got '" + text + "'");
}

int positive_integer(const std::string& text, const std::string& option) {
  try {
    std::size_t used = 0;
    const long value = std::stol(text, &used);
    if (used == text.size() && value > 0 && value < 1000000000) return static_cast<int>(value);
  } catch (const std::exception&) {
  }
  usage(option + " needs a positive integer, got '" + text + "'");
}

// The command line, checked option by option (a malformed value ends the bench with its usage).
struct CommandLine {
  bench::Options options;
  std::vector<std::string> names, reference_paths;
  std::string csv = "bench.csv", plots = "bench-", markdown_file;
  bool list = false;
};

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine line;
  auto& options = line.options;
  options.threads = {omp_get_max_threads()};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--smallest") {
      options.smallest = true;
    } else if (a == "--list") {
      line.list = true;
    } else if (a == "--cases" && has_value) {
      line.names = split(argv[++i]);
    } else if (a == "--variants" && has_value) {
      options.variants = split(argv[++i]);
    } else if (a == "--threads" && has_value) {
      options.threads.clear();
      for (const auto& t : split(argv[++i])) options.threads.push_back(positive_integer(t, "--threads"));
    } else if (a == "--explicit-steps" && has_value) {
      options.explicit_steps = positive_integer(argv[++i], "--explicit-steps");
    } else if (a == "--levels" && has_value) {
      for (const auto& r0 : split(argv[++i])) options.levels.push_back(positive_number(r0, "--levels"));
    } else if (a == "--reference" && has_value) {
      options.reference_r0 = positive_number(argv[++i], "--reference");
    } else if (a == "--reference-run" && has_value) {
      line.reference_paths.push_back(argv[++i]);
    } else if (a == "--casting-scene" && has_value) {
      options.casting_scene = argv[++i];
      if (!std::filesystem::is_regular_file(options.casting_scene)) usage("--casting-scene " + options.casting_scene + ": no such file");
    } else if (a == "--wait-for-reference") {
      options.wait_for_reference = true;
    } else if (a == "--save-references" && has_value) {
      options.save_references = argv[++i];
    } else if (a == "--csv" && has_value) {
      line.csv = argv[++i];
    } else if (a == "--plots" && has_value) {
      line.plots = argv[++i];
    } else if (a == "--markdown" && has_value) {
      line.markdown_file = argv[++i];
    } else {
      usage("unknown or incomplete argument '" + a + "'");
    }
  }
  return line;
}

// The cases --cases names, in the suite's order; all of them when it names none.
std::vector<bench::Case> chosen_cases(const std::vector<std::string>& names) {
  std::vector<bench::Case> chosen;
  for (const auto& c : bench::cases())
    if (names.empty() || std::find(names.begin(), names.end(), c.name) != names.end()) chosen.push_back(c);
  for (const auto& n : names) {
    bool known = false;
    for (const auto& c : bench::cases()) known = known || c.name == n;
    if (!known) usage("unknown case '" + n + "' (--list shows them)");
  }
  return chosen;
}

// Each reference is claimed by the case it is for, before anything is run: a reference for a
// case not run, or two for one case, is a mistake on the command line.
void claim_references(const std::vector<std::string>& reference_paths, const std::vector<bench::Case>& chosen,
                      bench::Options& options) {
  for (const auto& path : reference_paths) {
    std::string case_name;
    try {
      case_name = bench::reference_case(path);
    } catch (const std::exception& e) {
      usage(e.what());
    }
    const bool chosen_case = std::any_of(chosen.begin(), chosen.end(), [&](const bench::Case& c) { return c.name == case_name; });
    if (!chosen_case) usage("--reference-run " + path + " is for case '" + case_name + "', which is not run (--cases)");
    if (!options.references.emplace(case_name, path).second)
      usage("two references for case '" + case_name + "': " + options.references[case_name] + " and " + path);
  }
}

void make_folder(const std::filesystem::path& folder, const std::string& option) {
  if (folder.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    usage(option + ": cannot make the folder '" + folder.string() + "'" + (error ? ": " + error.message() : ""));
}

// The output folders are made (or refused) before a sweep that may run for hours, not after it.
void prepare_outputs(const CommandLine& line) {
  make_folder(std::filesystem::path(line.csv).parent_path(), "--csv " + line.csv);
  // A prefix ending in '/' names a folder; otherwise its last part begins each file name.
  make_folder(std::filesystem::path(line.plots).parent_path(), "--plots " + line.plots);
  if (!line.options.save_references.empty()) make_folder(line.options.save_references, "--save-references");
  if (!line.markdown_file.empty() && !std::filesystem::is_regular_file(line.markdown_file))
    usage("--markdown " + line.markdown_file + ": no such file (the bench splices its tables into an existing file)");
}

// Runs the chosen cases, then writes their plots and, with --markdown, their tables; the exit code.
int run_cases(const std::vector<bench::Case>& chosen, const CommandLine& line, const bench::RunContext& context) {
  const std::string& csv = line.csv;
  const std::string& plots = line.plots;
  const std::string& markdown_file = line.markdown_file;
  std::vector<bench::Measurement> rows;
  try {
    for (const auto& c : chosen) {
      const auto measured = c.run(line.options);
      rows.insert(rows.end(), measured.begin(), measured.end());
      bench::write_csv(csv, rows);  // after every case, so that a long sweep keeps what it measured
    }
    std::map<std::string, std::filesystem::path> pngs;
    {
      postproc::PrivateXServer display;
      pngs = bench::write_plots(plots, rows);
    }
    std::printf("wrote %s and %zu plot(s) %s*.png\n", csv.c_str(), pngs.size(), plots.c_str());
    if (!markdown_file.empty()) {
      const auto folder = std::filesystem::absolute(markdown_file).parent_path();
      for (const auto& c : chosen)
        if (const auto text = bench::markdown(c, rows, context, pngs, folder); !text.empty())
          bench::splice_markdown(markdown_file, c.name, text);
      std::printf("updated %s\n", markdown_file.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fibresph-bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CommandLine line = parse_command_line(argc, argv);
  if (line.list) {
    for (const auto& c : bench::cases()) std::printf("%-15s %s\n", c.name.c_str(), c.description.c_str());
    return 0;
  }
  auto& options = line.options;
  if (options.threads.empty()) usage("--threads is empty");
  const std::vector<bench::Case> chosen = chosen_cases(line.names);
  claim_references(line.reference_paths, chosen, options);
  prepare_outputs(line);
  const auto context = bench::current_context(argc, argv);
  options.provenance = "fibresph-bench at commit " + context.commit + " on " + context.machine + ", " + context.date;
  std::printf("fibresph-bench on %s, commit %s, %s\n", context.machine.c_str(), context.commit.c_str(),
              context.date.c_str());
  fibresph::start_solver_libraries();  // MPI_Init (0.29 s) in no run's time
  bench::print_header();
  options.report = bench::print_row;
  return run_cases(chosen, line, context);
}
