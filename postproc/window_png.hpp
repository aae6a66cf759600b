#pragma once
// What a VTK render window shows, saved as a PNG (written atomically): the last step of every
// picture and plot.
#include <filesystem>

class vtkRenderWindow;

namespace fibresph::postproc {

// Renders the window, reads its back buffer and writes it; throws std::runtime_error on failure.
void save_window_png(vtkRenderWindow* window, const std::filesystem::path& png);

}  // namespace fibresph::postproc
