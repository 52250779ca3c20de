// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_codec.h>

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

using namespace pcl_terrain;
using namespace pcl_terrain::fx6;

namespace {

std::vector<DecodeEvent>
decodeAll(StreamDecoder& decoder, const std::vector<std::uint8_t>& bytes, bool finish = true)
{
  decoder.feed(bytes.data(), bytes.size(), 42);
  if (finish)
    decoder.finish();
  std::vector<DecodeEvent> events;
  for (DecodeEvent event; decoder.next(event);)
    events.push_back(event);
  return events;
}

std::vector<XyRecord>
sampleXyRecords()
{
  std::vector<XyRecord> records(pixel_count);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    records[i].time_increment = static_cast<std::uint32_t>((i * 7919u) & 0xFFFFFFu);
    records[i].column = static_cast<std::uint8_t>(i % columns);
    records[i].row = static_cast<std::uint8_t>(i / columns);
  }
  return records;
}

std::vector<RangingRecord>
sampleRangingRecords()
{
  std::vector<RangingRecord> records(pixel_count);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    records[i].range = static_cast<std::uint16_t>((i * 37u) & 0x0FFFu);
    records[i].intensity = static_cast<std::uint16_t>((i * 101u) & 0x0FFFu);
  }
  return records;
}

} // namespace

TEST(Fx6Crc, MatchesXmodemCheckValue)
{
  const std::string check = "123456789";
  EXPECT_EQ(crc16Xmodem(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0x31C3);
  EXPECT_EQ(crc16Xmodem(nullptr, 0), 0x0000);
}

TEST(Fx6Command, GoldenBytesOfTheFourKnownCommands)
{
  using Bytes = std::array<std::uint8_t, short_message_size>;
  EXPECT_EQ(encodeCommand(Command::start_ranging),
            (Bytes{0xFF, 0xFF, 0xFF, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0xBA, 0x70, 0x04}));
  EXPECT_EQ(encodeCommand(Command::stop_ranging),
            (Bytes{0xFF, 0xFF, 0xFF, 0x00, 0x01, 0x00, 0x00, 0x00, 0x09, 0x3B, 0x78, 0x04}));
  EXPECT_EQ(encodeCommand(Command::rate_16hz),
            (Bytes{0xFF, 0xFF, 0xFF, 0x00, 0x01, 0x00, 0xCC, 0x00, 0x00, 0xF9, 0xC7, 0x04}));
  EXPECT_EQ(encodeCommand(Command::rate_8hz),
            (Bytes{0xFF, 0xFF, 0xFF, 0x00, 0x01, 0x00, 0xCC, 0x00, 0x01, 0xE9, 0xE6, 0x04}));
}

TEST(Fx6Command, RateCommandAcceptsOnly8And16)
{
  EXPECT_EQ(rateCommand(8), Command::rate_8hz);
  EXPECT_EQ(rateCommand(16), Command::rate_16hz);
  try {
    rateCommand(10);
    FAIL() << "expected InvalidParameter";
  }
  catch (const InvalidParameter& e) {
    EXPECT_NE(e.message().find("rate_hz = 10; expected 8 or 16"), std::string::npos) << e.message();
  }
}

TEST(Fx6Command, RoundTripsThroughTheDecoder)
{
  for (const Command command : {Command::start_ranging, Command::stop_ranging, Command::rate_16hz,
                                Command::rate_8hz}) {
    const auto bytes = encodeCommand(command);
    StreamDecoder decoder;
    const auto events = decodeAll(decoder, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    ASSERT_EQ(events.size(), 1u);
    ASSERT_EQ(events[0].outcome, DecodeOutcome::message);
    EXPECT_EQ(events[0].message.type, MessageType::command);
    ASSERT_TRUE(events[0].message.command().has_value());
    EXPECT_EQ(*events[0].message.command(), command);
  }
}

TEST(Fx6Response, RoundTripsPositiveAndNegative)
{
  std::vector<std::uint8_t> bytes;
  appendResponse(bytes, true, 0x12);
  appendResponse(bytes, false, 0x34);
  ASSERT_EQ(bytes.size(), 2 * short_message_size);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_TRUE(events[0].message.isPositiveResponse());
  EXPECT_EQ(events[0].message.header[4], 0x12);
  EXPECT_FALSE(events[1].message.isPositiveResponse());
  EXPECT_EQ(events[1].message.header[3], nak_code);
  EXPECT_EQ(events[1].stream_offset, short_message_size);
}

TEST(Fx6XyData, RoundTripsEveryField)
{
  const auto records = sampleXyRecords();
  std::vector<std::uint8_t> bytes;
  appendXyData(bytes, 1, records, 0xBEEF);
  ASSERT_EQ(bytes.size(), data_message_size);
  EXPECT_EQ(bytes.size(), 10280u);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 1u);
  const MessageView& m = events[0].message;
  EXPECT_EQ(m.type, MessageType::xy_data);
  EXPECT_EQ(m.frameIndex(), 1);
  EXPECT_EQ(m.sensorTimestamp(), 0xBEEF);
  EXPECT_EQ(m.host_stamp_us, 42u);
  const auto decoded = decodeXyData(m);
  ASSERT_EQ(decoded.size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(decoded[i].time_increment, records[i].time_increment);
    EXPECT_EQ(decoded[i].column, records[i].column);
    EXPECT_EQ(decoded[i].row, records[i].row);
  }
}

TEST(Fx6XyData, RejectsBadArguments)
{
  std::vector<std::uint8_t> bytes;
  EXPECT_THROW(appendXyData(bytes, 0, std::vector<XyRecord>(10), 0), InvalidParameter);
  EXPECT_THROW(appendXyData(bytes, 2, sampleXyRecords(), 0), InvalidParameter);
  auto records = sampleXyRecords();
  records[5].time_increment = 1u << 24;
  EXPECT_THROW(appendXyData(bytes, 0, records, 0), InvalidParameter);
}

TEST(Fx6RangingData, RoundTripsEveryField)
{
  const auto records = sampleRangingRecords();
  std::vector<std::uint8_t> bytes;
  appendRangingData(bytes, 0, records, 7);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 1u);
  const MessageView& m = events[0].message;
  EXPECT_EQ(m.type, MessageType::ranging_data);
  EXPECT_EQ(m.frameIndex(), 0);
  EXPECT_EQ(m.sensorTimestamp(), 7);
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const RangingRecord r = decodeRangingRecord(m.payload + i * record_size);
    EXPECT_EQ(r.range, records[i].range);
    EXPECT_EQ(r.intensity, records[i].intensity);
  }
}

TEST(Fx6RangingData, RecordLayoutMatchesTheProtocolNote)
{
  // range 0xABC (12 bits of b4 b5), intensity 0x5D7 = b0 (0x5D) << 4 | b4 >> 4 (0x7).
  const std::uint8_t bytes[6] = {0x5D, 0xFF, 0xFF, 0xFF, 0x7A, 0xBC};
  const RangingRecord r = decodeRangingRecord(bytes);
  EXPECT_EQ(r.range, 0xABC);
  EXPECT_EQ(r.intensity, 0x5D7); // b1 … b3 do not leak into the intensity
  std::uint8_t encoded[6];
  encodeRangingRecord(r, encoded);
  EXPECT_EQ(encoded[0], 0x5D);
  EXPECT_EQ(encoded[4], 0x7A);
  EXPECT_EQ(encoded[5], 0xBC);
}

TEST(Fx6Decoder, ReportsAnUnknownTypeAndResynchronises)
{
  std::vector<std::uint8_t> bytes = {0xFF, 0xFF, 0xFF, 0x00, 0x42, 0x00};
  appendResponse(bytes, true);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].outcome, DecodeOutcome::unknown_type);
  EXPECT_EQ(events[1].outcome, DecodeOutcome::message);
  EXPECT_EQ(decoder.counters().unknown_types, 1u);
  EXPECT_EQ(decoder.counters().skipped_bytes, 6u);
}

TEST(Fx6Decoder, ALongerRunOfSyncBytesIsNotAnError)
{
  std::vector<std::uint8_t> bytes = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  appendResponse(bytes, true);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].outcome, DecodeOutcome::message);
  EXPECT_EQ(events[0].stream_offset, 5u) << "the last three of the eight 0xFF";
  EXPECT_EQ(decoder.counters().skipped_bytes, 5u);
}

TEST(Fx6Decoder, WaitsForTheRestOfAMessageSplitAnywhere)
{
  std::vector<std::uint8_t> bytes;
  appendRangingData(bytes, 1, sampleRangingRecords(), 3);
  for (const std::size_t split : {1ul, 2ul, 3ul, 4ul, 9ul, 5000ul, bytes.size() - 1}) {
    StreamDecoder decoder;
    decoder.feed(bytes.data(), split, 1);
    DecodeEvent event;
    EXPECT_FALSE(decoder.next(event)) << split;
    decoder.feed(bytes.data() + split, bytes.size() - split, 2);
    ASSERT_TRUE(decoder.next(event)) << split;
    EXPECT_EQ(event.outcome, DecodeOutcome::message);
    EXPECT_EQ(event.message.host_stamp_us, 2u) << "stamp of the chunk with the last byte";
    EXPECT_FALSE(decoder.next(event));
  }
}

TEST(Fx6Decoder, AFlippedBodyByteIsOneCrcError)
{
  std::vector<std::uint8_t> bytes;
  appendRangingData(bytes, 0, sampleRangingRecords(), 0);
  bytes[500] ^= 0x01;
  appendResponse(bytes, true);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].outcome, DecodeOutcome::crc_error);
  EXPECT_EQ(events[1].outcome, DecodeOutcome::message);
  EXPECT_EQ(decoder.counters().crc_errors, 1u);
}

TEST(Fx6Decoder, AMessageCutShortIsTruncatedAndTheNextOneIsFound)
{
  std::vector<std::uint8_t> first;
  appendXyData(first, 0, sampleXyRecords(), 0);
  std::vector<std::uint8_t> bytes(first.begin(), first.begin() + 4000);
  appendRangingData(bytes, 1, sampleRangingRecords(), 0);
  StreamDecoder decoder;
  const auto events = decodeAll(decoder, bytes);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].outcome, DecodeOutcome::truncated);
  EXPECT_EQ(events[1].outcome, DecodeOutcome::message);
  EXPECT_EQ(events[1].message.type, MessageType::ranging_data);
  EXPECT_EQ(events[1].stream_offset, 4000u);
}

TEST(Fx6Decoder, TheEndOfTheStreamTruncatesAPendingMessage)
{
  std::vector<std::uint8_t> bytes;
  appendRangingData(bytes, 1, sampleRangingRecords(), 0);
  bytes.resize(bytes.size() / 2);
  StreamDecoder decoder;
  EXPECT_TRUE(decodeAll(decoder, bytes, false).empty());
  decoder.finish();
  DecodeEvent event;
  ASSERT_TRUE(decoder.next(event));
  EXPECT_EQ(event.outcome, DecodeOutcome::truncated);
  while (decoder.next(event))
    EXPECT_NE(event.outcome, DecodeOutcome::message);
  const auto& c = decoder.counters();
  EXPECT_EQ(c.bytes_fed, c.message_bytes + c.skipped_bytes + decoder.buffered());
  EXPECT_EQ(decoder.buffered(), 0u);
}
