// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_codec.h>

#include <algorithm>
#include <cstring>

namespace pcl_terrain::fx6 {

namespace {

// Slicing-by-8 tables: tables[k][x] is the CRC of byte x followed by k zero bytes, so that eight
// input bytes are folded in with independent look-ups (about 4x faster than byte by byte).
using CrcTables = std::array<std::array<std::uint16_t, 256>, 8>;

constexpr CrcTables
makeCrcTables()
{
  CrcTables tables{};
  for (unsigned byte = 0; byte < 256; ++byte) {
    auto crc = static_cast<std::uint16_t>(byte << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
    tables[0][byte] = crc;
  }
  for (std::size_t k = 1; k < 8; ++k)
    for (unsigned byte = 0; byte < 256; ++byte) {
      const std::uint16_t previous = tables[k - 1][byte];
      tables[k][byte] = static_cast<std::uint16_t>((previous << 8) ^ tables[0][previous >> 8]);
    }
  return tables;
}

constexpr CrcTables crc_tables = makeCrcTables();

std::array<std::uint8_t, 3>
commandCode(Command command) noexcept
{
  switch (command) {
  case Command::start_ranging:
    return {0x00, 0x00, 0x01};
  case Command::stop_ranging:
    return {0x00, 0x00, 0x09};
  case Command::rate_16hz:
    return {0xCC, 0x00, 0x00};
  case Command::rate_8hz:
    return {0xCC, 0x00, 0x01};
  }
  return {0x00, 0x00, 0x00};
}

constexpr std::array<Command, 4> all_commands{
    Command::start_ranging, Command::stop_ranging, Command::rate_16hz, Command::rate_8hz};

std::array<std::uint8_t, header_size>
dataHeader(MessageType type, std::uint8_t frame_index)
{
  if (frame_index > 1)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::appendData] frame_index = "
                                            << unsigned{frame_index} << "; expected 0 or 1");
  return {0x00, static_cast<std::uint8_t>(type), 0x00, frame_index, 0x00, 0x00};
}

void
checkRecordCount(const char* where, std::size_t count)
{
  if (count != pixel_count)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] records = " << count << "; expected "
                                            << pixel_count);
}

bool
isSyncAt(const std::uint8_t* p) noexcept
{
  return p[0] == sync_byte && p[1] == sync_byte && p[2] == sync_byte;
}

} // namespace

std::size_t
messageSize(std::uint8_t type) noexcept
{
  switch (static_cast<MessageType>(type)) {
  case MessageType::command:
  case MessageType::response:
    return short_message_size;
  case MessageType::xy_data:
  case MessageType::ranging_data:
    return data_message_size;
  }
  return 0;
}

const char*
commandName(Command command) noexcept
{
  switch (command) {
  case Command::start_ranging:
    return "start ranging";
  case Command::stop_ranging:
    return "stop ranging";
  case Command::rate_16hz:
    return "frame rate 16 Hz";
  case Command::rate_8hz:
    return "frame rate 8 Hz";
  }
  return "unknown command";
}

Command
rateCommand(unsigned rate_hz)
{
  if (rate_hz == 16)
    return Command::rate_16hz;
  if (rate_hz == 8)
    return Command::rate_8hz;
  PCL_TERRAIN_THROW(InvalidParameter,
                    "[pcl_terrain::fx6::rateCommand] rate_hz = " << rate_hz << "; expected 8 or 16");
}

std::uint16_t
crc16Xmodem(const std::uint8_t* data, std::size_t size) noexcept
{
  const auto& t = crc_tables;
  std::uint16_t crc = 0;
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    const std::uint8_t* b = data + i;
    crc = static_cast<std::uint16_t>(t[7][(crc >> 8) ^ b[0]] ^ t[6][(crc & 0xFF) ^ b[1]] ^
                                     t[5][b[2]] ^ t[4][b[3]] ^ t[3][b[4]] ^ t[2][b[5]] ^
                                     t[1][b[6]] ^ t[0][b[7]]);
  }
  for (; i < size; ++i)
    crc = static_cast<std::uint16_t>((crc << 8) ^ t[0][((crc >> 8) ^ data[i]) & 0xFF]);
  return crc;
}

std::array<std::uint8_t, short_message_size>
encodeCommand(Command command) noexcept
{
  const auto code = commandCode(command);
  std::array<std::uint8_t, short_message_size> bytes{
      sync_byte, sync_byte, sync_byte, 0x00, static_cast<std::uint8_t>(MessageType::command),
      0x00,      code[0],   code[1],   code[2]};
  const std::uint16_t crc = crc16Xmodem(bytes.data() + sync_size, header_size);
  bytes[9] = static_cast<std::uint8_t>(crc >> 8);
  bytes[10] = static_cast<std::uint8_t>(crc & 0xFF);
  bytes[11] = terminator;
  return bytes;
}

void
appendMessage(std::vector<std::uint8_t>& out,
              const std::array<std::uint8_t, header_size>& header,
              const std::uint8_t* payload,
              std::size_t payload_size)
{
  const std::size_t begin = out.size();
  out.resize(begin + short_message_size + payload_size);
  std::uint8_t* p = out.data() + begin;
  std::fill_n(p, sync_size, sync_byte);
  std::copy(header.begin(), header.end(), p + sync_size);
  if (payload_size > 0)
    std::memcpy(p + sync_size + header_size, payload, payload_size);
  const std::uint16_t crc = crc16Xmodem(p + sync_size, header_size + payload_size);
  std::uint8_t* tail = p + sync_size + header_size + payload_size;
  tail[0] = static_cast<std::uint8_t>(crc >> 8);
  tail[1] = static_cast<std::uint8_t>(crc & 0xFF);
  tail[2] = terminator;
}

void
appendResponse(std::vector<std::uint8_t>& out, bool positive, std::uint8_t detail)
{
  appendMessage(out,
                {0x00, static_cast<std::uint8_t>(MessageType::response), 0x00,
                 positive ? ack_code : nak_code, detail, 0x00},
                nullptr, 0);
}

void
encodeRangingRecord(const RangingRecord& record, std::uint8_t* bytes) noexcept
{
  const unsigned range = record.range & 0x0FFFu;
  const unsigned intensity = record.intensity & 0x0FFFu;
  bytes[0] = static_cast<std::uint8_t>(intensity >> 4);
  bytes[1] = 0;
  bytes[2] = 0;
  bytes[3] = 0;
  bytes[4] = static_cast<std::uint8_t>(((intensity & 0x0Fu) << 4) | (range >> 8));
  bytes[5] = static_cast<std::uint8_t>(range & 0xFFu);
}

void
appendXyData(std::vector<std::uint8_t>& out,
             std::uint8_t frame_index,
             const std::vector<XyRecord>& records,
             std::uint16_t sensor_timestamp)
{
  checkRecordCount("pcl_terrain::fx6::appendXyData", records.size());
  const auto header = dataHeader(MessageType::xy_data, frame_index);
  std::vector<std::uint8_t> payload(data_payload_size);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const XyRecord& record = records[i];
    if (record.time_increment > 0xFFFFFFu)
      PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::fx6::appendXyData] time_increment["
                                              << i << "] = " << record.time_increment
                                              << "; expected < 2^24");
    std::uint8_t* b = payload.data() + i * record_size;
    b[0] = 0;
    b[1] = static_cast<std::uint8_t>(record.time_increment >> 16);
    b[2] = static_cast<std::uint8_t>((record.time_increment >> 8) & 0xFFu);
    b[3] = static_cast<std::uint8_t>(record.time_increment & 0xFFu);
    b[4] = record.column;
    b[5] = record.row;
  }
  payload[pixel_count * record_size] = static_cast<std::uint8_t>(sensor_timestamp >> 8);
  payload[pixel_count * record_size + 1] = static_cast<std::uint8_t>(sensor_timestamp & 0xFFu);
  appendMessage(out, header, payload.data(), payload.size());
}

void
appendRangingData(std::vector<std::uint8_t>& out,
                  std::uint8_t frame_index,
                  const std::vector<RangingRecord>& records,
                  std::uint16_t sensor_timestamp)
{
  checkRecordCount("pcl_terrain::fx6::appendRangingData", records.size());
  const auto header = dataHeader(MessageType::ranging_data, frame_index);
  std::vector<std::uint8_t> payload(data_payload_size);
  for (std::size_t i = 0; i < pixel_count; ++i)
    encodeRangingRecord(records[i], payload.data() + i * record_size);
  payload[pixel_count * record_size] = static_cast<std::uint8_t>(sensor_timestamp >> 8);
  payload[pixel_count * record_size + 1] = static_cast<std::uint8_t>(sensor_timestamp & 0xFFu);
  appendMessage(out, header, payload.data(), payload.size());
}

std::uint16_t
MessageView::sensorTimestamp() const noexcept
{
  if (payload_size < timestamp_size)
    return 0;
  const std::uint8_t* t = payload + payload_size - timestamp_size;
  return static_cast<std::uint16_t>((t[0] << 8) | t[1]);
}

std::optional<Command>
MessageView::command() const noexcept
{
  if (type != MessageType::command)
    return std::nullopt;
  for (const Command candidate : all_commands) {
    const auto code = commandCode(candidate);
    if (std::equal(code.begin(), code.end(), header + 3))
      return candidate;
  }
  return std::nullopt;
}

std::vector<XyRecord>
decodeXyData(const MessageView& message)
{
  if (message.type != MessageType::xy_data || message.payload_size != data_payload_size)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::fx6::decodeXyData] message type 0x"
                                        << std::hex << unsigned(message.type)
                                        << "; expected an XY message (0x83)");
  std::vector<XyRecord> records(pixel_count);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const std::uint8_t* b = message.payload + i * record_size;
    records[i].time_increment = (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) | b[3];
    records[i].column = b[4];
    records[i].row = b[5];
  }
  return records;
}

void
StreamDecoder::feed(const std::uint8_t* data, std::size_t size, std::uint64_t host_stamp_us)
{
  if (size == 0)
    return;
  // Compact before growing, so that the buffer stays near one message plus one chunk.
  if (position_ > 0 && position_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(position_));
    buffer_offset_ += position_;
    position_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
  counters_.bytes_fed += size;
  chunk_ends_.emplace_back(buffer_offset_ + buffer_.size(), host_stamp_us);
}

void
StreamDecoder::reset() noexcept
{
  buffer_.clear();
  position_ = 0;
  buffer_offset_ = 0;
  chunk_ends_.clear();
  counters_ = DecoderCounters{};
  finished_ = false;
}

void
StreamDecoder::skip(std::size_t bytes) noexcept
{
  position_ += bytes;
  counters_.skipped_bytes += bytes;
}

std::uint64_t
StreamDecoder::stampAt(std::uint64_t end_offset) const noexcept
{
  for (const auto& [chunk_end, stamp] : chunk_ends_)
    if (chunk_end >= end_offset)
      return stamp;
  return chunk_ends_.empty() ? 0 : chunk_ends_.back().second;
}

bool
StreamDecoder::startsMessageWithin(std::size_t begin, std::size_t end) const noexcept
{
  const std::size_t limit = std::min(end, buffer_.size());
  for (std::size_t i = begin; i + sync_size + 2 <= limit; ++i)
    if (isSyncAt(&buffer_[i]) && buffer_[i + 3] != sync_byte && messageSize(buffer_[i + 4]) > 0)
      return true;
  return false;
}

bool
StreamDecoder::next(DecodeEvent& event)
{
  while (true) {
    // Drop stamps of chunks that lie wholly before the read position.
    while (chunk_ends_.size() > 1 && chunk_ends_.front().first <= buffer_offset_ + position_)
      chunk_ends_.pop_front();

    const std::size_t size = buffer_.size();
    std::size_t p = position_;
    while (p + sync_size <= size && !isSyncAt(&buffer_[p]))
      ++p;
    if (p + sync_size > size) {
      // No sync: keep a trailing partial sync (up to two 0xFF) unless the stream has ended.
      std::size_t keep = 0;
      if (!finished_)
        while (keep < 2 && keep < size - position_ && buffer_[size - 1 - keep] == sync_byte)
          ++keep;
      skip(size - position_ - keep);
      return false;
    }
    skip(p - position_);

    const std::size_t available = size - position_;
    if (available < sync_size + 2) { // need h0 and h1
      if (!finished_)
        return false;
      skip(available);
      return false;
    }
    if (buffer_[position_ + 3] == sync_byte) { // a longer run of 0xFF: the sync is its end
      skip(1);
      continue;
    }

    event.stream_offset = buffer_offset_ + position_;
    const std::uint8_t type = buffer_[position_ + 4];
    const std::size_t length = messageSize(type);
    if (length == 0) {
      ++counters_.unknown_types;
      event.outcome = DecodeOutcome::unknown_type;
      skip(1);
      return true;
    }
    if (available < length) {
      if (!finished_)
        return false;
      ++counters_.truncated;
      event.outcome = DecodeOutcome::truncated;
      skip(1);
      return true;
    }

    const std::uint8_t* m = &buffer_[position_];
    const std::size_t checked = length - sync_size - tail_size;
    const std::uint16_t stored =
        static_cast<std::uint16_t>((m[length - 3] << 8) | m[length - 2]);
    if (m[length - 1] == terminator && crc16Xmodem(m + sync_size, checked) == stored) {
      event.outcome = DecodeOutcome::message;
      event.message.type = static_cast<MessageType>(type);
      event.message.header = m + sync_size;
      event.message.payload_size = length - short_message_size;
      event.message.payload =
          event.message.payload_size > 0 ? m + sync_size + header_size : nullptr;
      event.message.host_stamp_us = stampAt(buffer_offset_ + position_ + length);
      ++counters_.messages;
      counters_.message_bytes += length;
      position_ += length;
      return true;
    }
    if (startsMessageWithin(position_ + sync_size, position_ + length)) {
      ++counters_.truncated;
      event.outcome = DecodeOutcome::truncated;
    }
    else {
      ++counters_.crc_errors;
      event.outcome = DecodeOutcome::crc_error;
    }
    skip(1);
    return true;
  }
}

} // namespace pcl_terrain::fx6
