// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/visualization/headless_display.h>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace pcl_terrain {

namespace {

constexpr const char* acquire_where = "pcl_terrain::HeadlessDisplay::acquire";
constexpr int start_timeout_ms = 10000;

std::weak_ptr<HeadlessDisplay>&
privateDisplay()
{
  static std::weak_ptr<HeadlessDisplay> display;
  return display;
}

/** The executable for `program`: itself if it names a path, else the first match on PATH. */
std::string
findExecutable(const std::string& program)
{
  if (program.find('/') != std::string::npos)
    return ::access(program.c_str(), X_OK) == 0 ? program : std::string();
  const char* path = std::getenv("PATH");
  std::istringstream directories(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string directory; std::getline(directories, directory, ':');) {
    const std::string candidate = (directory.empty() ? "." : directory) + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return {};
}

void
stopServer(pid_t pid)
{
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

/** Reads the display number Xvfb writes to `fd` once it accepts clients; empty on exit or timeout. */
std::string
readDisplayNumber(int fd)
{
  std::string number;
  pollfd readable{fd, POLLIN, 0};
  while (::poll(&readable, 1, start_timeout_ms) > 0) {
    char c = 0;
    if (::read(fd, &c, 1) != 1)
      return {};
    if (c == '\n')
      return number;
    number += c;
  }
  return {};
}

} // namespace

HeadlessDisplay::Ptr
HeadlessDisplay::acquire(const std::string& xvfb_executable)
{
  if (Ptr live = privateDisplay().lock())
    return live;
  if (const char* display = std::getenv("DISPLAY"); display != nullptr && *display != '\0')
    return Ptr(new HeadlessDisplay(display, -1));

  const std::string hint = "; install the package xvfb, or run the program under `xvfb-run -a`";
  const std::string executable = findExecutable(xvfb_executable);
  if (executable.empty())
    PCL_TERRAIN_THROW(DeviceError, "[" << acquire_where << "] no X display (DISPLAY is not set) and the X server '"
                                       << xvfb_executable << "' was not found to start a private one" << hint);

  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0)
    PCL_TERRAIN_THROW(DeviceError, "[" << acquire_where << "] cannot create a pipe to start " << executable << hint);
  // Keep the write end clear of stdin/stdout/stderr, which the child redirects.
  int write_fd = ::fcntl(pipe_fds[1], F_DUPFD_CLOEXEC, 3);
  ::close(pipe_fds[1]);
  // Everything the child needs is prepared before fork(): only async-signal-safe calls after it.
  const std::string fd_text = std::to_string(write_fd);
  std::vector<std::string> arguments{executable, "-displayfd", fd_text, "-nolisten", "tcp", "-screen", "0",
                                     "1280x1024x24"};
  std::vector<char*> argv;
  for (auto& argument : arguments)
    argv.push_back(argument.data());
  argv.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM); // the server never outlives the process that started it
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
    ::fcntl(write_fd, F_SETFD, 0);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(write_fd);
  if (pid < 0) {
    ::close(pipe_fds[0]);
    PCL_TERRAIN_THROW(DeviceError, "[" << acquire_where << "] cannot start " << executable << hint);
  }
  const std::string number = readDisplayNumber(pipe_fds[0]);
  ::close(pipe_fds[0]);
  if (number.empty()) {
    stopServer(pid);
    PCL_TERRAIN_THROW(DeviceError, "[" << acquire_where << "] no X display (DISPLAY is not set) and " << executable
                                       << " did not start within " << start_timeout_ms / 1000 << " s" << hint);
  }
  const Ptr display(new HeadlessDisplay(":" + number, pid));
  ::setenv("DISPLAY", display->name_.c_str(), 1);
  privateDisplay() = display;
  return display;
}

HeadlessDisplay::~HeadlessDisplay()
{
  if (server_pid_ <= 0)
    return;
  stopServer(server_pid_);
  ::unsetenv("DISPLAY");
}

} // namespace pcl_terrain
