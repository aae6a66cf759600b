#pragma once
// The suite's outputs: a line per run on the terminal, one CSV of every run, a PNG per case of error
// against wall time (one curve per variant and thread count; cost per step against particles for a
// case without an error measure, the scaling sweep), and the measured tables as Markdown
// with the machine and the commit, spliced into docs/benchmarks.md between two marker lines.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench_cases.hpp"
#include "measurement.hpp"

namespace fibresph::bench {

void print_header();
void print_row(const Measurement& m);

void write_csv(const std::filesystem::path& path, const std::vector<Measurement>& rows);

// One PNG per case (error against wall time, or cost per step against N), named <prefix><case>.png; returns them by case.
std::map<std::string, std::filesystem::path> write_plots(const std::filesystem::path& prefix,
                                                         const std::vector<Measurement>& rows);

struct RunContext {
  std::string machine;  // CPU model and cores
  std::string commit;   // short hash, "+ local changes" when the tree differs from it
  std::string date;     // UTC
  std::string command;  // the command line that made the tables
};
RunContext current_context(int argc, char** argv);

// The measured table of one case, with what was run, where, and its plot; empty without rows.
std::string markdown(const Case& c, const std::vector<Measurement>& rows, const RunContext& context,
                     const std::map<std::string, std::filesystem::path>& plots,
                     const std::filesystem::path& markdown_folder);

// Replaces what lies between the lines "<!-- fibresph-bench: CASE begin -->" and
// "<!-- fibresph-bench: CASE end -->" in `file` (appending both markers when absent), atomically:
// the prose around them and the other cases' tables stay.
void splice_markdown(const std::filesystem::path& file, const std::string& case_name, const std::string& generated);

}  // namespace fibresph::bench
