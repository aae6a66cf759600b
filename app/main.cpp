// fibresph: the command line. Thin: parses arguments, calls one function per verb, maps failures
// to exit codes (0 success, 1 internal error, 2 bad input, 3 unstable run).
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/run_command.hpp"
#include "io/scene_schema.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"fibresph: ISPH simulation of fibre-reinforced self-compacting concrete casting"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "fibresph 0.1.0");

  fibresph::app::RunOptions run;
  auto* run_cmd = cli.add_subcommand("run", "Run a scene and write ParaView files, metrics.csv and scene.json");
  run_cmd->add_option("scene", run.scene, "Scene file (JSON), see docs/scene-format.md")->required();
  run_cmd->add_option("--out", run.out, "Output folder (default: runs/<scene name>)");
  run_cmd->add_option("--set", run.overrides, "Override a scene key: --set material.tau0=150 (repeatable)")
      ->type_name("KEY=VALUE");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run_cmd->add_flag("--quiet", run.quiet, "No progress output");
  run_cmd->add_flag("--overwrite", run.overwrite, "Replace a previous run in the output folder");

  auto* keys_cmd = cli.add_subcommand("keys", "Print every scene key with unit, default and range (Markdown)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = cli.exit(error);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return fibresph::app::run_command(run);
    if (*keys_cmd) {
      std::fputs(fibresph::io::scene_schema_markdown().c_str(), stdout);
      return 0;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fibresph: internal error: %s\n", error.what());
    return 1;
  }
  return 0;
}
