// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/transport.h>

#include <string>

namespace pcl_terrain::fx6 {

/** \brief The FX6 through the operating system's serial device (termios, raw mode, 8N1).
 * \details The public driver opens the sensor's USB interface as a serial port, so this is the
 * first choice when the kernel creates /dev/ttyUSB* or /dev/ttyACM* for it.
 * \code
 * fx6::SerialTransport::Parameters p;
 * p.device = "/dev/ttyUSB0";
 * Fx6Grabber grabber(std::make_unique<fx6::SerialTransport>(p));
 * \endcode
 * \ingroup grabber
 */
class SerialTransport : public Transport {
public:
  /** \brief Settings. */
  struct Parameters {
    /** \brief Device path, e.g. /dev/ttyUSB0. */
    std::string device;
    /** \brief Baud rate. Not known for the FX6: 16 Hz × 10280 bytes needs ≥ 1.7 Mbaud, and
     * USB virtual serial ports (CDC ACM) ignore it. Standard termios rates 9600 … 4000000. */
    unsigned baud{3000000};
  };

  /** \brief Stores the settings; opens nothing.
   * \throws InvalidParameter if the device path is empty or the baud rate is not a termios rate
   */
  explicit SerialTransport(const Parameters& parameters);
  ~SerialTransport() override;

  SerialTransport(const SerialTransport&) = delete;
  SerialTransport&
  operator=(const SerialTransport&) = delete;

  /** \brief Opens and configures the device (raw, 8N1, no flow control, flushed).
   * \throws DeviceError naming the device: missing, permission denied (with the fix), not a
   * serial device, or the baud rate refused
   */
  void
  open() override;
  void
  close() noexcept override;
  bool
  isOpen() const noexcept override
  {
    return fd_ >= 0;
  }
  bool
  isLive() const noexcept override
  {
    return true;
  }
  void
  write(const std::uint8_t* data, std::size_t size) override;
  ReadResult
  read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override;
  std::string
  describe() const override
  {
    return "serial:" + parameters_.device;
  }

private:
  Parameters parameters_;
  int fd_{-1};
};

} // namespace pcl_terrain::fx6
