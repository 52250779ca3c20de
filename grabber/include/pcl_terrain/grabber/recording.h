// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/grabber/transport.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

/** \brief Recordings of the FX6 byte stream (format: docs/fx6.md, "Recording format").
 * \details A recording is a directory with
 * - `stream.fx6raw`: a 16-byte file header (`PCLTFX6R`, version 1 as uint32 LE, 4 zero bytes),
 *   then chunks: uint64 LE host time in µs, uint32 LE size, uint8 direction (0 sensor → host,
 *   1 host → sensor), 3 zero bytes, then `size` bytes exactly as the link carried them;
 * - `recording.yaml`: the source, the frame rate and the scan geometry needed to decode it, and
 *   the statistics of the recording session.
 * \ingroup grabber
 */
namespace pcl_terrain::fx6 {

/** \brief File name of the raw stream inside a recording directory. */
constexpr const char* raw_stream_file_name = "stream.fx6raw";
/** \brief File name of the recording's description inside a recording directory. */
constexpr const char* recording_info_file_name = "recording.yaml";
/** \brief Magic bytes at the start of a raw stream. */
constexpr char raw_stream_magic[8] = {'P', 'C', 'L', 'T', 'F', 'X', '6', 'R'};
/** \brief Format version written and read. */
constexpr std::uint32_t raw_stream_version = 1;
/** \brief Bytes of the file header. */
constexpr std::size_t raw_stream_header_size = 16;
/** \brief Bytes of a chunk header. */
constexpr std::size_t raw_chunk_header_size = 16;
/** \brief Largest chunk accepted when reading (a larger size field means corruption). */
constexpr std::uint32_t raw_chunk_max_size = 16u << 20;

/** \brief Direction of a recorded chunk. */
enum class ChunkDirection : std::uint8_t {
  from_sensor = 0, ///< bytes the host received
  to_sensor = 1    ///< bytes the host sent (commands)
};

/** \brief What recording.yaml holds. */
struct RecordingInfo {
  /** \brief The source as given to `pcl_terrain record`, e.g. "sim:boxes". */
  std::string source;
  /** \brief Requested frame rate, 8 or 16. */
  unsigned rate_hz{16};
  /** \brief The mirror model needed to turn the XY data into directions. */
  ScanGeometry::Parameters geometry;
  /** \brief Frames delivered while recording. */
  std::uint64_t frames{0};
  /** \brief Frames missing from the sensor's alternation while recording. */
  std::uint64_t dropped{0};
  /** \brief Damaged messages while recording. */
  std::uint64_t corrupt{0};
  /** \brief Measured frame rate while recording, Hz. */
  double measured_rate_hz{0.0};
  /** \brief Wall time the recording lasted, seconds. */
  double duration_s{0.0};
};

/** \brief Writes `directory`/recording.yaml atomically.
 * \throws IoError if it cannot be written
 */
void
writeRecordingInfo(const std::string& directory, const RecordingInfo& info);

/** \brief Reads `directory`/recording.yaml.
 * \throws IoError if it is missing; InvalidInput naming the file and field if it is malformed
 */
RecordingInfo
readRecordingInfo(const std::string& directory);

/** \brief Wraps another transport and writes every chunk it carries, both ways, to a raw stream.
 * \details The file is written as `<path>.part` and renamed to `path` by close(), so a complete
 * recording never has the final name while it is written. A write failure throws IoError out
 * of read()/write(), which ends a grabber's stream with that error.
 * \ingroup grabber
 */
class RecordingTransport : public Transport {
public:
  /** \brief Records `inner` into `path` (e.g. DIR/stream.fx6raw); opens nothing yet.
   * \throws InvalidParameter if inner is null or path empty
   */
  RecordingTransport(Transport::Ptr inner, std::string path);
  ~RecordingTransport() override;

  /** \brief Opens the inner transport, then the file.
   * \throws whatever the inner open() throws; IoError if the file cannot be created
   */
  void
  open() override;
  /** \brief Closes the inner transport and completes the file (flush and rename). */
  void
  close() noexcept override;
  bool
  isOpen() const noexcept override
  {
    return inner_->isOpen();
  }
  bool
  isLive() const noexcept override
  {
    return inner_->isLive();
  }
  void
  write(const std::uint8_t* data, std::size_t size) override;
  ReadResult
  read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override;
  std::string
  describe() const override
  {
    return inner_->describe();
  }

  /** \brief Bytes recorded so far (chunk payloads, both directions). */
  std::uint64_t
  bytesRecorded() const noexcept
  {
    return bytes_recorded_;
  }

  /** \brief The wrapped transport (to read a simulator's counters, for instance). */
  Transport&
  inner() noexcept
  {
    return *inner_;
  }

private:
  void
  append(ChunkDirection direction, std::uint64_t stamp_us, const std::uint8_t* data, std::size_t size);

  Transport::Ptr inner_;
  std::string path_;
  std::ofstream file_;
  bool file_open_{false};
  std::uint64_t bytes_recorded_{0};
};

/** \brief Plays a raw stream back, at the recorded pace or as fast as it is read.
 * \details Chunks come back with their recorded host times, so a grabber over a replay stamps
 * its frames exactly as the live grabber did and produces bit-identical clouds. Replay follows
 * the host's commands in the recording: if the recording starts with host → sensor bytes (a
 * grabber session), received bytes before the first "start ranging" are skipped, and after a
 * "stop ranging" received bytes are skipped until the next start; these bytes were not turned
 * into frames live either. A damaged file is reported when it is reached: read() throws
 * InvalidInput naming the file and the byte offset, after all chunks before it were delivered.
 * \code
 * Fx6Grabber grabber(std::make_unique<fx6::ReplayTransport>("drive/stream.fx6raw"), p);
 * \endcode
 * \ingroup grabber
 */
class ReplayTransport : public Transport {
public:
  /** \brief The longest wait between two chunks when replaying in real time: a longer gap in
   * the timestamps (a paused recorder, a clock jump) is shortened to this, with a PCL_WARN. */
  static constexpr std::chrono::seconds max_realtime_wait{1};

  /** \brief Replays `path`; `realtime` paces chunks by their recorded times (gaps capped at
   * max_realtime_wait). */
  explicit ReplayTransport(std::string path, bool realtime = false);

  /** \brief Opens the file and checks its header.
   * \throws IoError if it cannot be opened; InvalidInput if the header is wrong
   */
  void
  open() override;
  void
  close() noexcept override;
  bool
  isOpen() const noexcept override
  {
    return file_.is_open();
  }
  bool
  isLive() const noexcept override
  {
    return false;
  }
  /** \brief Ignored: a recording cannot answer. */
  void
  write(const std::uint8_t* data, std::size_t size) override;
  ReadResult
  read(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override;
  std::string
  describe() const override
  {
    return "replay:" + path_;
  }

  /** \brief Received bytes skipped because the host had not started (or had stopped) ranging. */
  std::uint64_t
  skippedBytes() const noexcept
  {
    return skipped_bytes_;
  }

  /** \brief Gaps in the timestamps that a real-time replay shortened to max_realtime_wait. */
  std::uint64_t
  shortenedGaps() const noexcept
  {
    return shortened_gaps_;
  }

private:
  bool
  loadChunk();

  std::string path_;
  bool realtime_;
  std::ifstream file_;
  std::uint64_t offset_{0};
  std::vector<std::uint8_t> chunk_;
  std::size_t chunk_position_{0};
  std::uint64_t chunk_stamp_us_{0};
  bool end_{false};
  bool passing_{true};
  bool first_chunk_{true};
  bool have_first_stamp_{false};
  std::uint64_t first_stamp_us_{0};
  std::chrono::steady_clock::time_point start_steady_;
  std::uint64_t skipped_bytes_{0};
  std::uint64_t shortened_gaps_{0};
};

} // namespace pcl_terrain::fx6
