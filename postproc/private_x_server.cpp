#include "postproc/private_x_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace fibresph::postproc {

namespace {
std::string find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string paths = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= paths.size()) {
    const std::size_t end = paths.find(':', start);
    const std::string dir = paths.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return {};
}
// Whether the server of display `number` accepts a connection on its local socket. VTK aborts the
// whole process on a failed connection, so this is checked before any window is made.
bool accepts_connections(const std::string& number) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string path = "/tmp/.X11-unix/X" + number;
  if (path.size() >= sizeof address.sun_path) return false;
  std::strcpy(address.sun_path, path.c_str());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (fd < 0) return false;
  const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return ok;
}
}  // namespace

PrivateXServer::PrivateXServer() {
  // Two tries: a server that reported its display but does not answer is replaced once.
  for (int attempt = 0;; ++attempt) {
    try {
      start();
      return;
    } catch (const DisplayError&) {
      if (attempt >= 1) throw;
    }
  }
}

void PrivateXServer::start() {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) {
    // VTK aborts the process when it cannot connect, so a local display (":N" or ":N.S") is
    // checked first, for up to 5 s: under load an Xvfb shared by parallel tests has been seen
    // not to answer (CI, "bad X server connection"). One that never answers is replaced by a
    // private Xvfb.
    const std::string value = display;
    if (value[0] != ':') {
      display_ = value;
      return;
    }
    const std::string number = value.substr(1, value.find('.') == std::string::npos ? std::string::npos : value.find('.') - 1);
    for (int tries = 0; tries < 50; ++tries) {
      if (accepts_connections(number)) {
        display_ = value;
        return;
      }
      ::usleep(100000);
    }
    std::fprintf(stderr, "fibresph: warning: the X server of DISPLAY=%s does not accept connections; starting a private Xvfb\n",
                 value.c_str());
    ::unsetenv("DISPLAY");
  }
  const std::string xvfb = find_in_path("Xvfb");
  if (xvfb.empty())
    throw DisplayError("no DISPLAY is set and Xvfb is not installed; VTK on Debian renders only through an X server. "
                       "Install it with 'sudo apt-get install xvfb xauth libgl1-mesa-dri' (scripts/setup.sh does), "
                       "or run under 'xvfb-run -a'");
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw DisplayError(std::string("cannot start Xvfb: pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw DisplayError(std::string("cannot start Xvfb: fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Xvfb writes the display number it picked to -displayfd: no races over free numbers.
    ::close(pipe_fds[0]);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    const std::string fd = std::to_string(pipe_fds[1]);
    ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  pid_ = pid;
  std::string number;
  pollfd wait{pipe_fds[0], POLLIN, 0};
  for (int tries = 0; tries < 300; ++tries) {  // up to 30 s: Xvfb starts slowly on a loaded machine
    if (::poll(&wait, 1, 100) > 0) {
      char buffer[16];
      const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
      if (n <= 0) break;
      number.append(buffer, buffer + n);
      if (number.find('\n') != std::string::npos) break;
    }
  }
  ::close(pipe_fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == '\r')) number.pop_back();
  if (number.empty()) {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    throw DisplayError("no DISPLAY is set and the private Xvfb (" + xvfb + ") did not start; try 'xvfb-run -a fibresph ...'");
  }
  bool ready = false;
  for (int tries = 0; tries < 150 && !ready; ++tries) {  // up to 15 s
    ready = accepts_connections(number);
    if (!ready) ::usleep(100000);
  }
  if (!ready) {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    throw DisplayError("no DISPLAY is set and the private Xvfb on :" + number + " does not accept connections; "
                       "try 'xvfb-run -a fibresph ...'");
  }
  display_ = ":" + number;
  ::setenv("DISPLAY", display_.c_str(), 1);
}

PrivateXServer::~PrivateXServer() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  ::waitpid(pid_, nullptr, 0);
  ::unsetenv("DISPLAY");
}

}  // namespace fibresph::postproc
