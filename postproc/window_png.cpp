#include "postproc/window_png.hpp"

#include <stdexcept>

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include "io/atomic_file.hpp"

namespace fibresph::postproc {

void save_window_png(vtkRenderWindow* window, const std::filesystem::path& png) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  capture->Update();
  io::write_atomically(png, [&](const std::filesystem::path& temporary) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputConnection(capture->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0) throw std::runtime_error("PNG writer failed for '" + png.string() + "'");
  });
}

}  // namespace fibresph::postproc
