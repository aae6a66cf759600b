#pragma once
// Debian's VTK renders only through an X server (no OSMesa, no EGL; ../shared/TOOLCHAIN.md). When
// DISPLAY is unset, a command that renders starts its own Xvfb for as long as it runs, instead of
// letting VTK abort with "bad X server connection". Either way it holds one connection to the server
// while it lives, so the server cannot reset between two windows.
#include <stdexcept>
#include <string>

#include <sys/types.h>

struct _XDisplay;  // Xlib's Display, kept out of this header

namespace fibresph::postproc {

class DisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PrivateXServer {
 public:
  // Connects to DISPLAY, or, when it is unset, empty or does not answer, starts Xvfb and points
  // DISPLAY at it. Throws DisplayError, saying how to install Xvfb, when it is missing or does not start.
  PrivateXServer();
  ~PrivateXServer();
  PrivateXServer(const PrivateXServer&) = delete;
  PrivateXServer& operator=(const PrivateXServer&) = delete;

  bool started() const { return pid_ > 0; }
  const std::string& display() const { return display_; }

 private:
  void start();  // one attempt: connect, or start Xvfb and connect; throws DisplayError
  pid_t pid_ = -1;
  _XDisplay* connection_ = nullptr;
  std::string display_;
};

}  // namespace fibresph::postproc
