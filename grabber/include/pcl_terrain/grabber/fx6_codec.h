// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

/** \brief The FX6 wire format: the one place where the bytes on the link are defined.
 * \details Every message, in both directions, is
 * \code
 * FF FF FF | h0 h1 h2 h3 h4 h5 | payload | crcH crcL | 04
 * \endcode
 * with `h1` the message type, the payload empty for commands and command responses and
 * `N × 6` record bytes followed by a 2-byte sensor timestamp for XY and ranging data
 * (N = 29 × 59 = 1711), and the CRC-16/XMODEM of header + payload stored big-endian before the
 * terminator `04`. docs/fx6.md lists which parts are certain (the four commands and their CRCs,
 * the record layouts) and which are this codec's reading of the public driver (the tail layout of
 * sensor messages, the contents of h0, h2, h4, h5).
 * \ingroup grabber
 */
namespace pcl_terrain::fx6 {

/** \brief Columns of the FX6 grid (horizontal, 50° field of view); the XY record byte b4. */
constexpr std::size_t columns = 29;
/** \brief Rows of the FX6 grid (vertical, 60° field of view); the XY record byte b5. */
constexpr std::size_t rows = 59;
/** \brief Pixels (records) per XY or ranging message. */
constexpr std::size_t pixel_count = columns * rows;

/** \brief The sync byte; three of them start every message. */
constexpr std::uint8_t sync_byte = 0xFF;
/** \brief Number of sync bytes. */
constexpr std::size_t sync_size = 3;
/** \brief Header bytes h0 … h5 after the sync bytes. */
constexpr std::size_t header_size = 6;
/** \brief Bytes per XY or ranging record. */
constexpr std::size_t record_size = 6;
/** \brief Bytes of the sensor timestamp after the records of a data message. */
constexpr std::size_t timestamp_size = 2;
/** \brief Bytes of the tail: CRC (2, big-endian) and terminator. */
constexpr std::size_t tail_size = 3;
/** \brief The last byte of every message. */
constexpr std::uint8_t terminator = 0x04;
/** \brief Size of a command and of a command response (no payload). */
constexpr std::size_t short_message_size = sync_size + header_size + tail_size;
/** \brief Payload size of an XY or ranging message (records and timestamp). */
constexpr std::size_t data_payload_size = pixel_count * record_size + timestamp_size;
/** \brief Size of an XY or ranging message: 10280 bytes. */
constexpr std::size_t data_message_size = short_message_size + data_payload_size;
/** \brief Ranging unit of the 12-bit range field, in metres (4 mm). */
constexpr float range_unit_m = 0.004f;
/** \brief Largest encodable range, in metres (4095 × 4 mm). */
constexpr float max_encodable_range_m = 4095 * range_unit_m;
/** \brief Scale of the 12-bit light volume: intensity = raw / 4096, in [0, 1). */
constexpr float intensity_scale = 1.0f / 4096.0f;
/** \brief `h3` of a positive command response. */
constexpr std::uint8_t ack_code = 0x06;
/** \brief `h3` of a negative command response (the simulator's choice; any code but ACK fails). */
constexpr std::uint8_t nak_code = 0x15;

/** \brief Message types (header byte h1). */
enum class MessageType : std::uint8_t {
  command = 0x01,      ///< host → sensor, 12 bytes
  response = 0x81,     ///< command response, 12 bytes; h3 == ack_code is positive
  xy_data = 0x83,      ///< scan pattern of frame h3 (0 or 1)
  ranging_data = 0x85, ///< ranges and intensities of frame h3 (0 or 1)
};

/** \brief Size in bytes of a message of type byte `type`, or 0 for an unknown type. */
std::size_t
messageSize(std::uint8_t type) noexcept;

/** \brief The four known commands. */
enum class Command {
  start_ranging, ///< c6 c7 c8 = 00 00 01
  stop_ranging,  ///< c6 c7 c8 = 00 00 09
  rate_16hz,     ///< c6 c7 c8 = CC 00 00
  rate_8hz,      ///< c6 c7 c8 = CC 00 01
};

/** \brief Human-readable name of a command ("start ranging", …), for messages. */
const char*
commandName(Command command) noexcept;

/** \brief The command that sets `rate_hz`.
 * \throws InvalidParameter unless rate_hz is 8 or 16
 */
Command
rateCommand(unsigned rate_hz);

/** \brief CRC-16/XMODEM (polynomial 0x1021, initial 0, no reflection, no final xor).
 * \details Check value: "123456789" → 0x31C3. Slicing-by-8 tables (docs/fx6.md, Performance).
 */
std::uint16_t
crc16Xmodem(const std::uint8_t* data, std::size_t size) noexcept;

/** \brief The 12 bytes of a command, CRC included (e.g. start → `… 00 00 01 BA 70 04`). */
std::array<std::uint8_t, short_message_size>
encodeCommand(Command command) noexcept;

/** \brief Appends one framed message: sync, `header`, `payload`, CRC and terminator.
 * \param[in,out] out the buffer the message is appended to
 * \param[in] header h0 … h5 (h1 is the type)
 * \param[in] payload records and timestamp for data messages, nothing otherwise
 * \param[in] payload_size bytes in payload
 */
void
appendMessage(std::vector<std::uint8_t>& out,
              const std::array<std::uint8_t, header_size>& header,
              const std::uint8_t* payload,
              std::size_t payload_size);

/** \brief Appends a command response: h3 = ack_code if positive (else nak_code), h4 = detail. */
void
appendResponse(std::vector<std::uint8_t>& out, bool positive, std::uint8_t detail = 0);

/** \brief One XY (scan pattern) record. */
struct XyRecord {
  /** \brief Time since the previous record in sensor clock ticks (24 bits: b1 b2 b3). */
  std::uint32_t time_increment{0};
  /** \brief Grid column, 0 … columns − 1 (b4). */
  std::uint8_t column{0};
  /** \brief Grid row, 0 … rows − 1 (b5). */
  std::uint8_t row{0};
};

/** \brief One ranging record as raw 12-bit fields. */
struct RangingRecord {
  /** \brief Range in units of range_unit_m; 0 means no return. */
  std::uint16_t range{0};
  /** \brief Light volume; 0 marks an invalid measurement (§4.3.1). */
  std::uint16_t intensity{0};
};

/** \brief Decodes the ranging record at `bytes` (6 bytes).
 * \details range = low 12 bits of `(b4 << 8) | b5`; intensity = `(b0 << 4) | (b4 >> 4)`.
 * b1 … b3 are not used (the public driver ORs b2 into the intensity, which we take for a defect).
 */
inline RangingRecord
decodeRangingRecord(const std::uint8_t* bytes) noexcept
{
  RangingRecord record;
  record.range = static_cast<std::uint16_t>(((bytes[4] & 0x0F) << 8) | bytes[5]);
  record.intensity = static_cast<std::uint16_t>((bytes[0] << 4) | (bytes[4] >> 4));
  return record;
}

/** \brief Writes the 6 bytes of a ranging record (b1 … b3 zero); fields are masked to 12 bits. */
void
encodeRangingRecord(const RangingRecord& record, std::uint8_t* bytes) noexcept;

/** \brief Appends an XY message for frame `frame_index` (0 or 1).
 * \throws InvalidParameter unless records.size() == pixel_count, frame_index <= 1 and every
 * time_increment fits in 24 bits
 */
void
appendXyData(std::vector<std::uint8_t>& out,
             std::uint8_t frame_index,
             const std::vector<XyRecord>& records,
             std::uint16_t sensor_timestamp);

/** \brief Appends a ranging message for frame `frame_index` (0 or 1).
 * \throws InvalidParameter unless records.size() == pixel_count and frame_index <= 1
 */
void
appendRangingData(std::vector<std::uint8_t>& out,
                  std::uint8_t frame_index,
                  const std::vector<RangingRecord>& records,
                  std::uint16_t sensor_timestamp);

/** \brief A decoded, CRC-checked message, pointing into the decoder's buffer.
 * \note Valid until the next StreamDecoder::feed(), reset() or destruction: copy what you keep.
 */
struct MessageView {
  /** \brief Message type (h1). */
  MessageType type{MessageType::response};
  /** \brief h0 … h5. */
  const std::uint8_t* header{nullptr};
  /** \brief Records and timestamp (data messages), or nullptr. */
  const std::uint8_t* payload{nullptr};
  /** \brief Bytes in payload. */
  std::size_t payload_size{0};
  /** \brief Host time at which the message's last byte was received, in µs. */
  std::uint64_t host_stamp_us{0};

  /** \brief Frame index (h3) of an XY or ranging message. */
  std::uint8_t
  frameIndex() const noexcept
  {
    return header[3];
  }

  /** \brief Whether a command response is positive (h3 == ack_code). */
  bool
  isPositiveResponse() const noexcept
  {
    return type == MessageType::response && header[3] == ack_code;
  }

  /** \brief The big-endian sensor timestamp after the records of a data message (0 otherwise). */
  std::uint16_t
  sensorTimestamp() const noexcept;

  /** \brief The known command this message carries, if it is one. */
  std::optional<Command>
  command() const noexcept;
};

/** \brief Decodes the records of an XY message.
 * \throws InvalidInput if `message` is not an XY message
 */
std::vector<XyRecord>
decodeXyData(const MessageView& message);

/** \brief What the decoder found at one place of the stream. */
enum class DecodeOutcome {
  message,     ///< a complete message with a valid CRC and terminator
  crc_error,   ///< a known type of full length whose CRC or terminator is wrong
  truncated,   ///< a message cut short: another message starts inside it, or the stream ended
  unknown_type ///< sync bytes followed by an unknown type byte
};

/** \brief One decoder event. */
struct DecodeEvent {
  /** \brief What was found. */
  DecodeOutcome outcome{DecodeOutcome::message};
  /** \brief The message (only for DecodeOutcome::message). */
  MessageView message;
  /** \brief Offset of the sync bytes in the whole stream fed so far. */
  std::uint64_t stream_offset{0};
};

/** \brief Counters of a StreamDecoder; bytes_fed == message_bytes + skipped_bytes + buffered. */
struct DecoderCounters {
  /** \brief Valid messages decoded. */
  std::uint64_t messages{0};
  /** \brief DecodeOutcome::crc_error events. */
  std::uint64_t crc_errors{0};
  /** \brief DecodeOutcome::truncated events. */
  std::uint64_t truncated{0};
  /** \brief DecodeOutcome::unknown_type events. */
  std::uint64_t unknown_types{0};
  /** \brief Bytes of valid messages. */
  std::uint64_t message_bytes{0};
  /** \brief Bytes discarded while searching for the next message. */
  std::uint64_t skipped_bytes{0};
  /** \brief Bytes given to feed(). */
  std::uint64_t bytes_fed{0};
};

/** \brief Splits a byte stream into messages, resynchronising on the sync bytes after damage.
 * \details Bytes are appended with feed(); next() returns one event at a time until it needs
 * more bytes. A candidate message starts at three sync bytes (the last three of a longer run of
 * 0xFF, so h0 can never be 0xFF) followed by a known type; it is accepted only if its terminator
 * and CRC are right. After a rejected candidate the search restarts one byte later, so an intact
 * message that follows damage is always found, even one that begins inside a truncated message.
 * Memory is bounded by one message plus the largest chunk fed.
 * \code
 * fx6::StreamDecoder decoder;
 * decoder.feed(bytes.data(), bytes.size(), stamp_us);
 * for (fx6::DecodeEvent event; decoder.next(event);)
 *   if (event.outcome == fx6::DecodeOutcome::message) handle(event.message);
 * \endcode
 * \note Not thread-safe; one thread feeds and reads.
 */
class StreamDecoder {
public:
  /** \brief Appends `size` bytes received at host time `host_stamp_us` (µs). */
  void
  feed(const std::uint8_t* data, std::size_t size, std::uint64_t host_stamp_us);

  /** \brief Declares the end of the stream: a pending incomplete message is then reported as
   * truncated and the remaining bytes are searched, instead of waiting for more.
   */
  void
  finish() noexcept
  {
    finished_ = true;
  }

  /** \brief The next event, or false when more bytes are needed (or, after finish(), none left). */
  bool
  next(DecodeEvent& event);

  /** \brief Forgets buffered bytes, counters and the finished state. */
  void
  reset() noexcept;

  /** \brief Counters since construction or reset(). */
  const DecoderCounters&
  counters() const noexcept
  {
    return counters_;
  }

  /** \brief Bytes fed but not yet consumed. */
  std::size_t
  buffered() const noexcept
  {
    return buffer_.size() - position_;
  }

private:
  std::uint64_t
  stampAt(std::uint64_t end_offset) const noexcept;

  bool
  startsMessageWithin(std::size_t begin, std::size_t end) const noexcept;

  void
  skip(std::size_t bytes) noexcept;

  std::vector<std::uint8_t> buffer_;
  std::size_t position_{0};
  std::uint64_t buffer_offset_{0}; // stream offset of buffer_[0]
  std::deque<std::pair<std::uint64_t, std::uint64_t>> chunk_ends_; // (end offset, stamp)
  DecoderCounters counters_;
  bool finished_{false};
};

} // namespace pcl_terrain::fx6
