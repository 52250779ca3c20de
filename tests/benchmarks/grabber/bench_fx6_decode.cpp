// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Decoding one FX6 ranging message (10280 bytes) into the organized 29 × 59 cloud: framing and
// CRC check (StreamDecoder) plus conversion (FrameConverter). Target ≤ 0.05 ms per frame.
// There is no stock PCL decoder of this format to run side by side.
#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/grabber/simulated_transport.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace pcl_terrain::fx6;

namespace {

// The bytes of one ranging message of frame 0 from the simulated FX6 over the "boxes" world,
// and the patterns of both frames, as the grabber would have cached them.
struct Input {
  std::vector<std::uint8_t> message;
  FrameConverter converter;

  Input()
  {
    SimulatedTransport::Parameters p;
    p.realtime = false;
    SimulatedTransport sim(p);
    sim.open();
    const auto start = encodeCommand(Command::start_ranging);
    sim.write(start.data(), start.size());
    StreamDecoder decoder;
    std::vector<std::uint8_t> buffer(16384);
    const ScanGeometry geometry(p.geometry);
    for (int i = 0; i < 100 && message.empty(); ++i) {
      const auto r = sim.read(buffer.data(), buffer.size(), std::chrono::milliseconds(1));
      decoder.feed(buffer.data(), r.size, r.host_stamp_us);
      for (DecodeEvent e; decoder.next(e);) {
        if (e.outcome != DecodeOutcome::message)
          continue;
        if (e.message.type == MessageType::xy_data)
          converter.setPattern(ScanPattern(geometry, e.message.frameIndex(), decodeXyData(e.message)));
        if (e.message.type == MessageType::ranging_data && message.empty()) {
          const std::uint8_t* begin = e.message.header - sync_size;
          message.assign(begin, begin + data_message_size);
        }
      }
    }
    if (message.size() != data_message_size || !converter.hasPattern(0)) {
      std::fprintf(stderr, "BENCHMARK SETUP CHECK FAILED: no ranging message from the simulator\n");
      std::abort();
    }
  }
};

const Input&
input()
{
  static const Input in;
  return in;
}

void
BM_Fx6DecodeRangingToCloud(benchmark::State& state)
{
  const Input& in = input();
  StreamDecoder decoder;
  pcl::PointCloud<pcl::PointXYZI> cloud;
  std::size_t valid = 0;
  for (auto _ : state) {
    decoder.reset();
    decoder.feed(in.message.data(), in.message.size(), 1);
    DecodeEvent event;
    if (!decoder.next(event) || event.outcome != DecodeOutcome::message)
      state.SkipWithError("message not decoded");
    in.converter.convert(event.message, cloud, nullptr);
    benchmark::DoNotOptimize(cloud.points.data());
    benchmark::ClobberMemory();
  }
  for (const auto& p : cloud.points)
    valid += std::isfinite(p.x) ? 1 : 0;
  if (valid < 1000)
    state.SkipWithError("the decoded cloud has too few valid points");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["valid_points"] = static_cast<double>(valid);
}
BENCHMARK(BM_Fx6DecodeRangingToCloud)->Unit(benchmark::kMicrosecond);

void
BM_Fx6ConvertOnly(benchmark::State& state)
{
  const Input& in = input();
  MessageView view;
  view.type = MessageType::ranging_data;
  view.header = in.message.data() + sync_size;
  view.payload = view.header + header_size;
  view.payload_size = data_payload_size;
  pcl::PointCloud<pcl::PointXYZI> cloud;
  Images images;
  const bool with_images = state.range(0) != 0;
  for (auto _ : state) {
    in.converter.convert(view, cloud, with_images ? &images : nullptr);
    benchmark::DoNotOptimize(cloud.points.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Fx6ConvertOnly)->Arg(0)->Arg(1)->ArgName("images")->Unit(benchmark::kMicrosecond);

void
BM_Fx6Crc16(benchmark::State& state)
{
  const Input& in = input();
  for (auto _ : state)
    benchmark::DoNotOptimize(crc16Xmodem(in.message.data() + sync_size, data_message_size - 6));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * (data_message_size - 6)));
}
BENCHMARK(BM_Fx6Crc16)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
