// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain record`: records the raw FX6 byte stream of a sensor, or of the simulated FX6.

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/recording.h>
#include <pcl_terrain/grabber/source.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct RecordOptions {
  std::string source;
  unsigned rate_hz{16};
  double duration_s{0.0};
  std::string output;
  fx6::SourceOptions source_options;
  unsigned usb_endpoint_in{0x81};
  unsigned usb_endpoint_out{0x02};
};

volatile std::sig_atomic_t interrupted = 0;

extern "C" void
onInterrupt(int)
{
  interrupted = 1;
}

void
printProgress(const Fx6Grabber::Statistics& s, double elapsed_s)
{
  std::fprintf(stderr, "\rrecording: %6.1f s, %llu frames, %.1f Hz, %llu dropped, %llu corrupt",
               elapsed_s, static_cast<unsigned long long>(s.frames_received), s.meanRateHz(),
               static_cast<unsigned long long>(s.frames_dropped),
               static_cast<unsigned long long>(s.messages_corrupt));
}

void
runRecord(RecordOptions options)
{
  const fs::path directory(options.output);
  const fs::path stream = directory / fx6::raw_stream_file_name;
  createOutputDirectory(options.output);
  if (fs::exists(stream))
    PCL_TERRAIN_THROW(IoError, stream.string() << ": a recording exists already; choose "
                                                  "another -o or remove it");
  if (options.usb_endpoint_in > 0xFF || options.usb_endpoint_out > 0xFF)
    PCL_TERRAIN_THROW(InvalidParameter, "--usb-in/--usb-out: expected endpoint addresses 0 … 0xff");
  options.source_options.usb_endpoint_in = static_cast<std::uint8_t>(options.usb_endpoint_in);
  options.source_options.usb_endpoint_out = static_cast<std::uint8_t>(options.usb_endpoint_out);
  options.source_options.rate_hz = options.rate_hz;

  Fx6Grabber::Parameters parameters;
  parameters.rate_hz = options.rate_hz;
  parameters.geometry = options.source_options.geometry;
  Fx6Grabber grabber(std::make_unique<fx6::RecordingTransport>(
                         fx6::makeTransport(options.source, options.source_options),
                         stream.string()),
                     parameters);

  grabber.start();
  // Written as soon as the sensor streams, so that even an interrupted recording can be replayed.
  fx6::RecordingInfo info;
  info.source = options.source;
  info.rate_hz = options.rate_hz;
  info.geometry = parameters.geometry;
  fx6::writeRecordingInfo(directory.string(), info);
  interrupted = 0;
  const auto previous_handler = std::signal(SIGINT, onInterrupt);
  const auto begin = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  double last_progress = 0.0;
  while (grabber.isRunning() && !interrupted &&
         (options.duration_s <= 0.0 || elapsed() < options.duration_s)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (elapsed() - last_progress >= 1.0) {
      last_progress = elapsed();
      printProgress(grabber.getStatistics(), last_progress);
    }
  }
  grabber.stop();
  std::signal(SIGINT, previous_handler);
  const Fx6Grabber::Statistics s = grabber.getStatistics();
  printProgress(s, elapsed());
  std::fprintf(stderr, "\n");

  info.frames = s.frames_received;
  info.dropped = s.frames_dropped;
  info.corrupt = s.messages_corrupt;
  info.measured_rate_hz = s.meanRateHz();
  info.duration_s = elapsed();
  fx6::writeRecordingInfo(directory.string(), info);
  std::printf("recorded %llu frames in %.1f s (%.2f Hz measured), %llu dropped, %llu corrupt -> %s\n",
              static_cast<unsigned long long>(s.frames_received), info.duration_s,
              info.measured_rate_hz, static_cast<unsigned long long>(s.frames_dropped),
              static_cast<unsigned long long>(s.messages_corrupt), options.output.c_str());
  grabber.rethrowError();
}

void
setupRecord(CLI::App& app)
{
  auto options = std::make_shared<RecordOptions>();
  CLI::App* sub = app.add_subcommand(
      "record", "Record the raw byte stream of an FX6 (or of the simulated FX6) into a directory");
  sub->add_option("--source", options->source,
                  "serial:DEVICE (e.g. serial:/dev/ttyUSB0), usb:VID:PID (hex ids, see lsusb) or "
                  "sim[:WORLD] with WORLD = flat | boxes | campus or a world file (.yaml)")
      ->required();
  sub->add_option("--rate", options->rate_hz, "Frame rate to request, Hz")
      ->check(CLI::IsMember({8u, 16u}))
      ->capture_default_str();
  sub->add_option("--duration", options->duration_s,
                  "Seconds to record; 0 records until Ctrl-C")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("-o,--output", options->output,
                  "Recording directory (created; gets stream.fx6raw and recording.yaml)")
      ->required();
  sub->add_option("--baud", options->source_options.baud, "Baud rate of a serial: source")
      ->capture_default_str();
  sub->add_option("--tx", options->source_options.geometry.tx_ticks,
                  "The sensor's Tx (inner-axis period, printed on its back), clock ticks")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--ty", options->source_options.geometry.ty_ticks,
                  "The sensor's Ty (outer-axis period, printed on its back), clock ticks")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--usb-interface", options->source_options.usb_interface,
                  "USB interface number of a usb: source")
      ->capture_default_str();
  sub->add_option("--usb-in", options->usb_endpoint_in, "Bulk IN endpoint of a usb: source")
      ->capture_default_str();
  sub->add_option("--usb-out", options->usb_endpoint_out, "Bulk OUT endpoint of a usb: source")
      ->capture_default_str();
  sub->footer("Examples:\n"
              "  pcl_terrain record --source sim:boxes --duration 5 -o drive_sim\n"
              "  pcl_terrain record --source sim:samples/worlds/campus_loop.yaml --duration 10 -o drive_campus\n"
              "  pcl_terrain record --source serial:/dev/ttyUSB0 --tx 10000 --ty 580000 -o drive1\n"
              "  pcl_terrain record --source usb:1234:5678 --rate 8 --duration 60 -o drive2\n"
              "Prints progress to stderr and a one-line summary (frames, measured rate, dropped, "
              "corrupt).\nTurn a recording into PCD files with `pcl_terrain replay`. "
              "Format and udev rule: docs/fx6.md.");
  sub->callback([options] { runRecord(*options); });
}

const bool record_registered = registerCommand("record", &setupRecord);

} // namespace

} // namespace pcl_terrain::apps
