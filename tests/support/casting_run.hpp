#pragma once
// One coarse casting with fibres, run to its end by the command line, for the tests that read a
// run folder (render, report, resume). Under ctest it is made once per ctest invocation, by the
// fixture test CastingRun.* into FIBRESPH_CASTING_RUN (tests/CMakeLists.txt); a test executable
// run by hand makes its own, once per process. Each test ran it again before: five render and
// report tests and two resume tests took 0.6 s of casting each, 20 min of one core under the
// sanitizers.
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace fibresph::testing {

inline int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string casting_run_scene() { return std::string(FIBRESPH_SOURCE_DIR) + "/examples/paper/square_gap50_uhpscc1.json"; }
// 0.6 s of the pour at r0 = 10 mm: seven frames, a checkpoint at each, fibres in the mould.
inline const std::string casting_run_options =
    " --set resolution.r0=0.01 --set time.end=0.6 --set output.interval=0.1 --threads 1 --quiet";
constexpr double casting_run_end = 0.6;

// Runs the casting into dir (removed first); the command's exit status.
inline int make_casting_run(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  return shell(std::string(FIBRESPH_BINARY) + " run " + casting_run_scene() + " --out " + dir.string() + casting_run_options);
}

// The folder the shared run is in, for reading only: a test that writes into a run copies it.
inline std::filesystem::path casting_run_folder() {
  if (const char* shared = std::getenv("FIBRESPH_CASTING_RUN")) return shared;
  struct OwnRun {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("fibresph_test_casting_run_" + std::to_string(::getpid()));
    int status = make_casting_run(dir);
    ~OwnRun() { std::filesystem::remove_all(dir); }
  };
  static const OwnRun own;
  if (own.status != 0)
    throw std::runtime_error("the shared casting run failed (exit " + std::to_string(own.status) + "): " +
                             casting_run_scene() + casting_run_options);
  return own.dir;
}

// A copy of the shared run that a test may write into (its report, its pictures).
inline std::filesystem::path copy_of_casting_run(const std::filesystem::path& to) {
  std::filesystem::remove_all(to);
  std::filesystem::copy(casting_run_folder(), to, std::filesystem::copy_options::recursive);
  return to;
}

}  // namespace fibresph::testing
