#pragma once
// `fibresph report DIR` writes DIR/report.html: one self-contained page (images and plots inlined
// as PNG data, readable offline) with the scene's parameters, the key numbers of the run, snapshots
// and plots, and links to the CSV files the numbers come from. Every key number is also in a
// data-value attribute, exactly as in its CSV, so that the page can be checked against them.
#include <filesystem>
#include <string>
#include <vector>

#include "postproc/run_description.hpp"
#include "postproc/run_postprocess.hpp"

namespace fibresph::postproc {

struct ReportFigure {
  std::filesystem::path png;  // absolute, or relative to the run folder
  std::string caption;
};

struct KeyNumber {
  std::string key, label, shown, source;  // source: the CSV it comes from
  double value = 0.0;
};

// The key numbers of a post-processed run (fill time, fill fraction, mix left in the hopper,
// leaks, fibre share near walls, orientation factors, length error, wall-clock time).
std::vector<KeyNumber> key_numbers(const RunDescription& run, const PostprocessSummary& summary);

void write_report(const RunDescription& run, const PostprocessSummary& summary, const std::vector<ReportFigure>& images,
                  const std::vector<ReportFigure>& plots, const std::filesystem::path& html);

}  // namespace fibresph::postproc
