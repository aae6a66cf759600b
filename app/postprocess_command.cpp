#include "app/postprocess_command.hpp"

#include <cstdio>

#include "io/run_folder.hpp"
#include "io/scene.hpp"
#include "postproc/run_postprocess.hpp"

namespace fibresph::app {

int postprocess_command(const PostprocessOptions& options) {
  try {
    auto run = postproc::open_run(options.dir);
    if (options.cell_size > 0.0) run.cell_size = options.cell_size;
    if (options.distance_bin > 0.0) run.distance_bin = options.distance_bin;
    const auto summary = postproc::postprocess_run(run);
    if (!options.quiet) {
      std::printf("fibresph: post-processed %d frames of %s:", summary.frames, options.dir.c_str());
      for (const auto& file : summary.written) std::printf(" %s", file.c_str());
      std::printf("\n");
      if (!summary.fibre_history.empty()) {
        const auto& last = summary.fibre_history.back();
        std::printf("fibresph: at t = %g s: %d fibres in the moulds, %.1f %% within one fibre length of a wall "
                    "(the mix there: %.1f %%), <|p_x|> = %.3f, <|p_y|> = %.3f\n",
                    last.time, last.fibres_in_moulds, 100 * last.near_fibre_share, 100 * last.near_mix_share,
                    last.orientation_factor[0], last.orientation_factor[1]);
      }
    }
    return 0;
  } catch (const io::SceneError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
  } catch (const io::RunFolderError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
  }
  return 2;
}

}  // namespace fibresph::app
