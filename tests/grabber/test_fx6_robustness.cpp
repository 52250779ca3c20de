// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Seeded corruption of FX6 streams: the decoder never crashes or hangs, recovers every intact
// message after damage, and its byte counters always add up.
#include <pcl_terrain/grabber/fx6_codec.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace pcl_terrain::fx6;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes
randomMessage(std::mt19937& rng)
{
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes out;
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
  case 0:
    appendResponse(out, byte(rng) % 2 == 0, static_cast<std::uint8_t>(byte(rng)));
    break;
  case 1: {
    const auto command = encodeCommand(static_cast<Command>(byte(rng) % 4));
    out.assign(command.begin(), command.end());
    break;
  }
  case 2: {
    std::vector<XyRecord> records(pixel_count);
    for (auto& r : records) {
      r.time_increment = static_cast<std::uint32_t>(byte(rng) * 97);
      r.column = static_cast<std::uint8_t>(byte(rng) % columns);
      r.row = static_cast<std::uint8_t>(byte(rng) % rows);
    }
    appendXyData(out, static_cast<std::uint8_t>(byte(rng) % 2), records,
                 static_cast<std::uint16_t>(byte(rng) << 8 | byte(rng)));
    break;
  }
  default: {
    std::vector<RangingRecord> records(pixel_count);
    for (auto& r : records) {
      r.range = static_cast<std::uint16_t>((byte(rng) << 4 | byte(rng) >> 4) & 0x0FFF);
      r.intensity = static_cast<std::uint16_t>((byte(rng) << 4 | byte(rng) >> 4) & 0x0FFF);
    }
    appendRangingData(out, static_cast<std::uint8_t>(byte(rng) % 2), records,
                      static_cast<std::uint16_t>(byte(rng)));
    break;
  }
  }
  return out;
}

Bytes
garbage(std::mt19937& rng, std::size_t max_size, bool allow_sync_byte)
{
  std::uniform_int_distribution<int> byte(0, allow_sync_byte ? 255 : 254);
  Bytes out(std::uniform_int_distribution<std::size_t>(1, max_size)(rng));
  for (auto& b : out)
    b = static_cast<std::uint8_t>(byte(rng));
  return out;
}

// Feeds `stream` in random chunk sizes and collects every valid message.
std::vector<Bytes>
decodeInChunks(StreamDecoder& decoder, const Bytes& stream, std::mt19937& rng)
{
  std::vector<Bytes> messages;
  std::size_t fed = 0;
  std::uint64_t stamp = 0;
  auto drain = [&] {
    for (DecodeEvent event; decoder.next(event);)
      if (event.outcome == DecodeOutcome::message) {
        const std::uint8_t* begin = event.message.header - sync_size;
        messages.emplace_back(begin, begin + short_message_size + event.message.payload_size);
      }
  };
  while (fed < stream.size()) {
    const std::size_t n =
        std::min(stream.size() - fed, std::uniform_int_distribution<std::size_t>(1, 6000)(rng));
    decoder.feed(stream.data() + fed, n, ++stamp);
    fed += n;
    drain();
  }
  decoder.finish();
  drain();
  return messages;
}

void
expectBytesAddUp(const StreamDecoder& decoder, std::size_t stream_size)
{
  const DecoderCounters& c = decoder.counters();
  EXPECT_EQ(c.bytes_fed, stream_size);
  EXPECT_EQ(decoder.buffered(), 0u);
  EXPECT_EQ(c.bytes_fed, c.message_bytes + c.skipped_bytes);
}

} // namespace

TEST(Fx6Robustness, EveryIntactMessageAfterDamageIsRecovered)
{
  std::mt19937 rng{42};
  std::size_t damaged_total = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes stream;
    std::vector<Bytes> intact;
    const int count = std::uniform_int_distribution<int>(2, 6)(rng);
    bool damaged_any = false;
    for (int m = 0; m < count; ++m) {
      Bytes message = randomMessage(rng);
      const int damage = std::uniform_int_distribution<int>(0, 9)(rng);
      std::uniform_int_distribution<std::size_t> position(0, message.size() - 1);
      if (damage == 0) { // flip 1 to 3 bytes anywhere, sync and tail included
        const int flips = std::uniform_int_distribution<int>(1, 3)(rng);
        for (int f = 0; f < flips; ++f)
          message[position(rng)] ^= static_cast<std::uint8_t>(
              std::uniform_int_distribution<int>(1, 255)(rng));
      }
      else if (damage == 1) { // truncated
        message.resize(std::uniform_int_distribution<std::size_t>(1, message.size() - 1)(rng));
      }
      else if (damage == 2) { // bytes lost in the middle
        const std::size_t from = position(rng);
        const std::size_t to =
            std::min(message.size(), from + std::uniform_int_distribution<std::size_t>(1, 64)(rng));
        message.erase(message.begin() + static_cast<std::ptrdiff_t>(from),
                      message.begin() + static_cast<std::ptrdiff_t>(to));
      }
      else if (damage == 3) { // garbage before an intact message
        const Bytes noise = garbage(rng, 300, true);
        stream.insert(stream.end(), noise.begin(), noise.end());
      }
      const bool is_damaged = damage <= 2;
      damaged_any = damaged_any || is_damaged;
      damaged_total += is_damaged;
      if (!is_damaged)
        intact.push_back(message);
      stream.insert(stream.end(), message.begin(), message.end());
    }
    StreamDecoder decoder;
    const std::vector<Bytes> decoded = decodeInChunks(decoder, stream, rng);
    ASSERT_EQ(decoded.size(), intact.size()) << "trial " << trial;
    for (std::size_t i = 0; i < intact.size(); ++i)
      ASSERT_EQ(decoded[i], intact[i]) << "trial " << trial << ", message " << i;
    EXPECT_EQ(decoder.counters().messages, intact.size());
    expectBytesAddUp(decoder, stream.size());
    if (!damaged_any) {
      EXPECT_EQ(decoder.counters().crc_errors + decoder.counters().truncated, 0u);
    }
  }
  EXPECT_GT(damaged_total, 1000u) << "the cases should damage many messages";
}

TEST(Fx6Robustness, RandomGarbageNeverYieldsAMessage)
{
  std::mt19937 rng{7};
  for (int trial = 0; trial < 1000; ++trial) {
    Bytes stream = garbage(rng, 20000, true);
    // Salt with sync bytes and known types so that candidates are tried, not just skipped.
    for (int k = 0; k < 20; ++k) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, stream.size() - 1)(rng);
      const Bytes header = {0xFF, 0xFF, 0xFF, 0x00,
                            std::array<std::uint8_t, 4>{0x01, 0x81, 0x83, 0x85}[k % 4]};
      stream.insert(stream.begin() + static_cast<std::ptrdiff_t>(at), header.begin(), header.end());
    }
    StreamDecoder decoder;
    EXPECT_TRUE(decodeInChunks(decoder, stream, rng).empty()) << "trial " << trial;
    expectBytesAddUp(decoder, stream.size());
    EXPECT_GT(decoder.counters().crc_errors + decoder.counters().truncated, 0u);
  }
}

TEST(Fx6Robustness, GarbageWithoutSyncBytesIsSkippedExactly)
{
  std::mt19937 rng{1234};
  for (int trial = 0; trial < 500; ++trial) {
    Bytes stream;
    std::size_t garbage_bytes = 0;
    std::size_t messages = 0;
    for (int m = 0; m < 4; ++m) {
      const Bytes noise = garbage(rng, 500, false);
      garbage_bytes += noise.size();
      stream.insert(stream.end(), noise.begin(), noise.end());
      const Bytes message = randomMessage(rng);
      stream.insert(stream.end(), message.begin(), message.end());
      ++messages;
    }
    StreamDecoder decoder;
    EXPECT_EQ(decodeInChunks(decoder, stream, rng).size(), messages);
    const DecoderCounters& c = decoder.counters();
    EXPECT_EQ(c.skipped_bytes, garbage_bytes) << "trial " << trial;
    EXPECT_EQ(c.crc_errors + c.truncated + c.unknown_types, 0u) << "trial " << trial;
  }
}
