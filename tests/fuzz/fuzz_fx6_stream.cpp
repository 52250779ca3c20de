// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The FX6 byte stream, decoded as the grabber does: StreamDecoder, then XY messages into scan
// patterns and ranging messages into clouds (fx6::FrameConverter).
// The first byte chooses how the rest is read: even, as the raw stream, fed in chunks whose sizes
// come from the stream itself; odd, as message bodies that get a valid frame and CRC, since a
// mutated 10 kB data message would otherwise almost never pass its CRC and reach the converter.
#include "fuzz_input.h"

#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <array>
#include <vector>

namespace {

using namespace pcl_terrain::fx6;

/** The grabber's handling of one decoded message (Fx6Grabber::handleEvent, deliverFrame). */
void
handle(const MessageView& message, FrameConverter& converter)
{
  static const ScanGeometry geometry;
  pcl_terrain_fuzz::refuseOnlyWithError([&] {
    if (message.type == MessageType::xy_data)
      converter.setPattern(ScanPattern(geometry, message.frameIndex(), decodeXyData(message)));
    else if (message.type == MessageType::ranging_data && message.frameIndex() <= 1) {
      pcl::PointCloud<pcl::PointXYZI> cloud;
      Images images;
      converter.convert(message, cloud, &images);
    }
  });
}

/** Frames each (type, frame index, body) of the input as a message with a valid CRC. */
std::vector<std::uint8_t>
framedMessages(const std::uint8_t* data, std::size_t size)
{
  constexpr std::array<MessageType, 4> types{MessageType::command, MessageType::response, MessageType::xy_data,
                                             MessageType::ranging_data};
  std::vector<std::uint8_t> stream;
  while (size >= 2) {
    const MessageType type = types[data[0] % types.size()];
    // The body from the input, zero-padded to the type's length.
    std::vector<std::uint8_t> payload(messageSize(static_cast<std::uint8_t>(type)) - short_message_size);
    const std::size_t taken = std::min(size - 2, payload.size());
    std::copy(data + 2, data + 2 + taken, payload.begin());
    appendMessage(stream, {0x00, static_cast<std::uint8_t>(type), 0x00, data[1], 0x00, 0x00}, payload.data(),
                  payload.size());
    data += 2 + taken;
    size -= 2 + taken;
  }
  return stream;
}

} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  const bool framed = (data[0] & 1u) != 0;
  const std::vector<std::uint8_t> stream = framed ? framedMessages(data + 1, size - 1)
                                                  : std::vector<std::uint8_t>(data + 1, data + size);
  StreamDecoder decoder;
  FrameConverter converter;
  std::size_t fed = 0;
  std::uint64_t stamp_us = 0;
  while (fed < stream.size()) {
    // Chunks of 1 to 256 bytes, as a serial or USB read returns them.
    const std::size_t chunk = std::min<std::size_t>(stream.size() - fed, 1 + stream[fed]);
    decoder.feed(stream.data() + fed, chunk, stamp_us += 1000);
    fed += chunk;
    for (DecodeEvent event; decoder.next(event);)
      if (event.outcome == DecodeOutcome::message)
        handle(event.message, converter);
  }
  decoder.finish();
  for (DecodeEvent event; decoder.next(event);)
    if (event.outcome == DecodeOutcome::message)
      handle(event.message, converter);
  const DecoderCounters& counters = decoder.counters();
  // The decoder's documented invariant; with nothing buffered after finish().
  if (counters.bytes_fed != counters.message_bytes + counters.skipped_bytes)
    __builtin_trap();
  return 0;
}
