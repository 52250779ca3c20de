// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/serial_transport.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace pcl_terrain::fx6 {

namespace {

constexpr std::array<std::pair<unsigned, speed_t>, 20> baud_rates{{
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000}, {1200, B1200},       {4800, B4800},
}};

speed_t
speedFor(unsigned baud)
{
  for (const auto& [rate, speed] : baud_rates)
    if (rate == baud)
      return speed;
  PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::SerialTransport] baud = "
                                          << baud
                                          << "; expected a termios rate such as 115200, "
                                             "921600, 3000000 or 4000000");
}

} // namespace

SerialTransport::SerialTransport(const Parameters& parameters) : parameters_(parameters)
{
  if (parameters_.device.empty())
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::fx6::SerialTransport] device is empty; expected a path "
                      "such as /dev/ttyUSB0");
  speedFor(parameters_.baud);
}

SerialTransport::~SerialTransport() { close(); }

void
SerialTransport::open()
{
  if (isOpen())
    return;
  const std::string& device = parameters_.device;
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENODEV || error == ENXIO)
      PCL_TERRAIN_THROW(DeviceError, describe() << ": no such device (is the FX6 plugged in? "
                                                   "`ls /dev/ttyUSB* /dev/ttyACM*` lists "
                                                   "serial devices)");
    if (error == EACCES || error == EPERM)
      PCL_TERRAIN_THROW(DeviceError,
                        describe() << ": permission denied; add yourself to the group of the "
                                      "device (usually `sudo usermod -aG dialout $USER`, then "
                                      "log in again) or install the udev rule of docs/fx6.md");
    PCL_TERRAIN_THROW(DeviceError, describe() << ": cannot open: " << std::strerror(error));
  }
  termios tty{};
  if (::tcgetattr(fd, &tty) != 0) {
    const int error = errno;
    ::close(fd);
    PCL_TERRAIN_THROW(DeviceError, describe() << ": not a serial device ("
                                              << std::strerror(error) << ")");
  }
  ::cfmakeraw(&tty);
  tty.c_cflag |= CLOCAL | CREAD;
  tty.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  tty.c_cc[VMIN] = 0;
  tty.c_cc[VTIME] = 0;
  const speed_t speed = speedFor(parameters_.baud);
  if (::cfsetispeed(&tty, speed) != 0 || ::cfsetospeed(&tty, speed) != 0 ||
      ::tcsetattr(fd, TCSANOW, &tty) != 0) {
    const int error = errno;
    ::close(fd);
    PCL_TERRAIN_THROW(DeviceError, describe() << ": cannot set raw mode at " << parameters_.baud
                                              << " baud: " << std::strerror(error));
  }
  ::tcflush(fd, TCIOFLUSH);
  fd_ = fd;
}

void
SerialTransport::close() noexcept
{
  if (fd_ >= 0)
    ::close(fd_);
  fd_ = -1;
}

void
SerialTransport::write(const std::uint8_t* data, std::size_t size)
{
  if (!isOpen())
    PCL_TERRAIN_THROW(DeviceError, describe() << ": write on a closed device");
  std::size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd_, data + written, size - written);
    if (n > 0) {
      written += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) > 0 && !(p.revents & (POLLERR | POLLHUP)))
        continue;
    }
    PCL_TERRAIN_THROW(DeviceError, describe() << ": device lost while writing ("
                                              << std::strerror(errno) << ")");
  }
}

Transport::ReadResult
SerialTransport::read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout)
{
  if (!isOpen())
    PCL_TERRAIN_THROW(DeviceError, describe() << ": read on a closed device");
  ReadResult result;
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready < 0) {
    if (errno == EINTR)
      return result;
    PCL_TERRAIN_THROW(DeviceError, describe() << ": poll failed: " << std::strerror(errno));
  }
  if (ready == 0)
    return result;
  if (p.revents & POLLIN) {
    const ssize_t n = ::read(fd_, buffer, capacity);
    if (n > 0) {
      result.size = static_cast<std::size_t>(n);
      result.host_stamp_us = hostNowUs();
      return result;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR))
      return result;
  }
  // Readable with nothing to read, hang-up or error: the device has gone (unplugged).
  PCL_TERRAIN_THROW(DeviceError, describe() << ": device lost (unplugged or powered off)");
}

} // namespace pcl_terrain::fx6
