// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/grabber/transport.h>

#include <pcl/io/grabber.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace pcl_terrain {

/** \brief The Nippon Signal FX6 as a pcl::Grabber: organized 29 × 59 clouds at 8 or 16 Hz (§3.2.2).
 * \details Wires a fx6::Transport (serial device, USB, replay or simulator), the fx6::StreamDecoder
 * and the fx6::FrameConverter on a worker thread. start() opens the transport and, for a live
 * sensor, sends stop, the frame rate and start, each retried up to `command_attempts` times until
 * the sensor ACKs (as the public driver does); then the worker decodes the stream and fires
 * - `sig_cb_fx6_point_cloud`: the organized cloud in laser3d (x fwd, y left, z up), NaN points and
 *   intensity 0 for invalid pixels, header.stamp = host reception time in µs;
 * - `sig_cb_fx6_images`: the range and intensity images of the same frame;
 * - `sig_cb_fx6_error`: once, when the stream ends with an error (device lost, damaged
 *   recording); the grabber then stops by itself (isRunning() false) and rethrowError() rethrows.
 *
 * Counters (getStatistics()): frames received; frames dropped (missing from the sensor's 0/1
 * alternation, or ranging data before its scan pattern); corrupt messages (CRC errors, truncated
 * messages, unknown types, unusable scan patterns).
 * \code
 * fx6::SimulatedTransport::Parameters sim;
 * pcl_terrain::Fx6Grabber grabber(std::make_unique<fx6::SimulatedTransport>(sim));
 * std::function<pcl_terrain::Fx6Grabber::sig_cb_fx6_point_cloud> callback =
 *     [](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) { use(cloud); };
 * grabber.registerCallback(callback);
 * grabber.start();   // throws DeviceError if the sensor is missing or does not answer
 * ...
 * grabber.stop();
 * \endcode
 * \note Callbacks run on the worker thread and must not call stop() or the destructor; an
 * exception thrown by a callback ends the stream like a device error.
 * \ingroup grabber
 */
class Fx6Grabber : public pcl::Grabber {
public:
  /** \brief Signal: one organized cloud per frame. */
  using sig_cb_fx6_point_cloud = void(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr&);
  /** \brief Signal: range and intensity images per frame. */
  using sig_cb_fx6_images = void(const fx6::Images::ConstPtr&);
  /** \brief Signal: the stream ended with this error message. */
  using sig_cb_fx6_error = void(const std::string&);

  /** \brief Settings. */
  struct Parameters {
    /** \brief Frame rate to request, 8 or 16 Hz. */
    unsigned rate_hz{16};
    /** \brief The sensor's mirror model (Tx, Ty per device). */
    fx6::ScanGeometry::Parameters geometry;
    /** \brief How long to wait for the response to one command attempt. */
    std::chrono::milliseconds command_timeout{500};
    /** \brief Attempts per command (the public driver: 3). */
    unsigned command_attempts{3};
    /** \brief Longest single wait of the worker for bytes (bounds the latency of stop()). */
    std::chrono::milliseconds read_timeout{50};
    /** \brief header.frame_id of the clouds. */
    std::string frame_id{"laser3d"};
  };

  /** \brief Counters since the last start(). */
  struct Statistics {
    /** \brief Frames delivered. */
    std::uint64_t frames_received{0};
    /** \brief Frames missing from the alternation, or unusable for lack of a scan pattern. */
    std::uint64_t frames_dropped{0};
    /** \brief Damaged messages: crc_errors + truncated + unknown_types + bad_patterns. */
    std::uint64_t messages_corrupt{0};
    /** \brief Messages with a wrong CRC or terminator. */
    std::uint64_t crc_errors{0};
    /** \brief Messages cut short. */
    std::uint64_t truncated{0};
    /** \brief Sync bytes followed by an unknown type. */
    std::uint64_t unknown_types{0};
    /** \brief XY messages with a valid CRC but an impossible pattern. */
    std::uint64_t bad_patterns{0};
    /** \brief Bytes skipped outside valid messages. */
    std::uint64_t skipped_bytes{0};
    /** \brief header.stamp of the first frame delivered, µs (0 before any). */
    std::uint64_t first_stamp_us{0};
    /** \brief header.stamp of the last frame delivered, µs (0 before any). */
    std::uint64_t last_stamp_us{0};

    /** \brief The mean frame rate over the whole stream, Hz: (frames − 1) / (last − first
     * stamp); 0 before two frames. */
    double
    meanRateHz() const noexcept
    {
      return frames_received >= 2 && last_stamp_us > first_stamp_us
                 ? static_cast<double>(frames_received - 1) * 1e6 /
                       static_cast<double>(last_stamp_us - first_stamp_us)
                 : 0.0;
    }
  };

  /** \brief Takes ownership of `transport`; opens nothing.
   * \throws InvalidParameter if transport is null, the rate is not 8 or 16, command_attempts is
   * 0, a timeout is not positive, or the geometry is invalid
   */
  Fx6Grabber(fx6::Transport::Ptr transport, const Parameters& parameters);

  /** \brief Takes ownership of `transport`, with default Parameters (16 Hz, default geometry).
   * \throws InvalidParameter if transport is null
   */
  explicit Fx6Grabber(fx6::Transport::Ptr transport);

  /** \brief Stops and joins the worker; never throws. */
  ~Fx6Grabber() noexcept override;

  /** \brief Opens the transport, configures a live sensor and starts the worker.
   * \details No effect if running. Either the grabber runs afterwards or start() throws and
   * isRunning() stays false with the transport closed.
   * \throws DeviceError if the device cannot be opened or does not acknowledge a command;
   * what the transport's open() throws
   */
  void
  start() override;

  /** \brief Stops the worker, sends "stop ranging" to a live sensor (best effort), closes the
   * transport. No callback runs after stop() returns. Safe to call repeatedly. */
  void
  stop() override;

  /** \brief "Fx6Grabber". */
  std::string
  getName() const override
  {
    return "Fx6Grabber";
  }

  /** \brief Whether the worker is streaming (false after an error or end of a recording). */
  bool
  isRunning() const override
  {
    return running_.load();
  }

  /** \brief The measured frame rate over the last 16 frames (host stamps), 0 before 2 frames. */
  float
  getFramesPerSecond() const override
  {
    return measured_fps_.load();
  }

  /** \brief Sets the frame rate; if running, restarts with the new rate (stop, rate, start).
   * \throws InvalidParameter unless 8 or 16; what start() throws
   */
  void
  setFrameRate(unsigned rate_hz);

  /** \brief The requested frame rate in Hz. */
  unsigned
  getFrameRate() const noexcept
  {
    return parameters_.rate_hz;
  }

  /** \brief A snapshot of the counters. */
  Statistics
  getStatistics() const;

  /** \brief Whether the last stream ended with an error. */
  bool
  hasError() const;

  /** \brief Rethrows the error that ended the last stream, if any (with its original type). */
  void
  rethrowError() const;

  /** \brief The transport (for its description or a simulator's counters). */
  const fx6::Transport&
  transport() const noexcept
  {
    return *transport_;
  }

protected:
  /** \brief Handles one decoded event; `deliver` is false during the command handshake. */
  void
  handleEvent(const fx6::DecodeEvent& event, bool deliver);

private:
  void
  run();

  void
  drain(bool deliver);

  void
  sendCommand(fx6::Command command);

  void
  deliverFrame(const fx6::MessageView& message);

  fx6::Transport::Ptr transport_;
  Parameters parameters_;
  fx6::ScanGeometry geometry_;
  fx6::StreamDecoder decoder_;
  fx6::FrameConverter converter_;
  std::vector<std::uint8_t> read_buffer_;

  boost::signals2::signal<sig_cb_fx6_point_cloud>* cloud_signal_;
  boost::signals2::signal<sig_cb_fx6_images>* images_signal_;
  boost::signals2::signal<sig_cb_fx6_error>* error_signal_;

  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<float> measured_fps_{0.0f};
  std::atomic<std::uint64_t> frames_received_{0};
  std::atomic<std::uint64_t> frames_dropped_{0};
  std::atomic<std::uint64_t> bad_patterns_{0};
  std::atomic<std::uint64_t> crc_errors_{0};
  std::atomic<std::uint64_t> truncated_{0};
  std::atomic<std::uint64_t> unknown_types_{0};
  std::atomic<std::uint64_t> skipped_bytes_{0};
  std::atomic<std::uint64_t> first_stamp_us_{0};
  std::atomic<std::uint64_t> last_stamp_us_{0};
  bool positive_response_{false};
  bool negative_response_{false};
  int last_frame_index_{-1};
  std::array<std::uint64_t, 16> recent_stamps_{};
  std::size_t recent_count_{0};

  mutable std::mutex error_mutex_;
  std::exception_ptr error_;
};

/** \brief A grabber over a recording directory (`pcl_terrain record`), like PCL's file grabbers.
 * \details Reads DIR/recording.yaml for the scan geometry and plays DIR/stream.fx6raw, as fast as
 * possible or at the recorded pace. The stream ends by itself (isRunning() turns false); a
 * damaged file ends it with an InvalidInput error naming the offset (hasError(), rethrowError()).
 * \ingroup grabber
 */
class Fx6ReplayGrabber : public Fx6Grabber {
public:
  /** \brief Opens nothing yet.
   * \throws IoError / InvalidInput if recording.yaml is missing or malformed
   */
  explicit Fx6ReplayGrabber(const std::string& recording_directory, bool realtime = false);

  /** \brief "Fx6ReplayGrabber". */
  std::string
  getName() const override
  {
    return "Fx6ReplayGrabber";
  }
};

} // namespace pcl_terrain
