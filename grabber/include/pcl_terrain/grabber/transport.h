// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace pcl_terrain::fx6 {

/** \brief A byte link to an FX6 (or to something that speaks like one).
 * \details Implementations: SerialTransport (the OS serial device), UsbTransport (libusb-1.0
 * bulk endpoints), ReplayTransport (a recorded stream), SimulatedTransport (a simulated sensor),
 * and RecordingTransport (records whatever another transport carries). The byte stream is
 * decoded by StreamDecoder; a transport knows nothing of messages.
 * \note Thread safety: none. One thread at a time uses a transport (Fx6Grabber uses it from the
 * caller's thread in start()/stop() and from its worker thread in between, never both).
 * \ingroup grabber
 */
class Transport {
public:
  /** \brief Owning pointer; a grabber owns its transport. */
  using Ptr = std::unique_ptr<Transport>;

  /** \brief Outcome of read(). */
  struct ReadResult {
    /** \brief Bytes written into the buffer (0 on timeout). */
    std::size_t size{0};
    /** \brief Host time at which the bytes were received, µs since the Unix epoch for live
     * sources, the recorded time for a replay. */
    std::uint64_t host_stamp_us{0};
    /** \brief True when no byte will ever come again (end of a recording). */
    bool end_of_stream{false};
  };

  virtual ~Transport() = default;

  /** \brief Opens the link.
   * \throws DeviceError if the device is missing or not permitted (the message says how to fix
   * it); IoError or InvalidInput for a recording that cannot be read
   */
  virtual void
  open() = 0;

  /** \brief Closes the link; safe to call when closed. */
  virtual void
  close() noexcept = 0;

  /** \brief Whether open() succeeded and close() has not been called since. */
  virtual bool
  isOpen() const noexcept = 0;

  /** \brief Whether a sensor answers commands (false for a replay, which only plays bytes). */
  virtual bool
  isLive() const noexcept = 0;

  /** \brief Sends bytes (a command) to the sensor.
   * \throws DeviceError if the link is closed or lost
   */
  virtual void
  write(const std::uint8_t* data, std::size_t size) = 0;

  /** \brief Reads what is available, waiting at most `timeout` for the first byte.
   * \throws DeviceError if the link is closed or was lost (unplugged); InvalidInput for a
   * damaged recording
   */
  virtual ReadResult
  read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) = 0;

  /** \brief The source in the form the command line takes, e.g. "serial:/dev/ttyUSB0". */
  virtual std::string
  describe() const = 0;
};

/** \brief The host clock: µs since the Unix epoch (std::chrono::system_clock). */
std::uint64_t
hostNowUs() noexcept;

} // namespace pcl_terrain::fx6
