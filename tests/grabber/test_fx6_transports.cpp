// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/recording.h>
#include <pcl_terrain/grabber/serial_transport.h>
#include <pcl_terrain/grabber/simulated_transport.h>
#include <pcl_terrain/grabber/source.h>
#include <pcl_terrain/grabber/usb_transport.h>

#include <error_message.h>
#include <scratch_directory.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

using namespace pcl_terrain;
using namespace pcl_terrain::fx6;
namespace fs = std::filesystem;
using pcl_terrain_test::errorMessage;
using std::chrono::milliseconds;

namespace {

// What readEvents() saw of one event: views into the decoder do not outlive the next feed().
struct Seen {
  DecodeOutcome outcome;
  MessageType type;
  unsigned frame_index;
  bool positive;
  std::uint64_t stamp_us;
};

// Reads from the transport until `wanted` events were decoded (at most 200 reads).
std::vector<Seen>
readEvents(Transport& transport, StreamDecoder& decoder, std::size_t wanted)
{
  std::vector<std::uint8_t> buffer(8192);
  std::vector<Seen> events;
  for (int i = 0; i < 200 && events.size() < wanted; ++i) {
    const auto r = transport.read(buffer.data(), buffer.size(), milliseconds(20));
    decoder.feed(buffer.data(), r.size, r.host_stamp_us);
    for (DecodeEvent e; decoder.next(e);) {
      const bool is_message = e.outcome == DecodeOutcome::message;
      events.push_back({e.outcome, e.message.type,
                        is_message && e.message.payload_size > 0 ? e.message.frameIndex() : 0u,
                        is_message && e.message.isPositiveResponse(), e.message.host_stamp_us});
    }
  }
  return events;
}

} // namespace

TEST(Fx6SerialTransport, AMissingDeviceIsAClearDeviceError)
{
  SerialTransport transport({"/dev/ttyFX6-does-not-exist", 3000000});
  const std::string message = errorMessage<DeviceError>([&] { transport.open(); });
  EXPECT_NE(message.find("serial:/dev/ttyFX6-does-not-exist: no such device"), std::string::npos)
      << message;
  EXPECT_FALSE(transport.isOpen());
}

TEST(Fx6SerialTransport, AFileThatIsNotATerminalIsRejected)
{
  SerialTransport transport({"/dev/null", 115200});
  const std::string message = errorMessage<DeviceError>([&] { transport.open(); });
  EXPECT_NE(message.find("serial:/dev/null: not a serial device"), std::string::npos) << message;
}

TEST(Fx6SerialTransport, PermissionDeniedSaysHowToFixIt)
{
  if (::geteuid() == 0)
    GTEST_SKIP() << "running as root: file permissions do not apply";
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const fs::path device = dir / "ttyLocked";
  std::ofstream(device.string()) << "x";
  fs::permissions(device, fs::perms::none);
  SerialTransport transport({device.string(), 115200});
  const std::string message = errorMessage<DeviceError>([&] { transport.open(); });
  EXPECT_NE(message.find("permission denied"), std::string::npos) << message;
  EXPECT_NE(message.find("dialout"), std::string::npos) << message;
}

TEST(Fx6SerialTransport, RejectsAnUnknownBaudRate)
{
  const std::string message =
      errorMessage<InvalidParameter>([] { SerialTransport transport({"/dev/ttyUSB0", 12345}); });
  EXPECT_NE(message.find("baud = 12345"), std::string::npos) << message;
  EXPECT_THROW(SerialTransport({"", 115200}), InvalidParameter);
}

TEST(Fx6SerialTransport, CarriesBytesBothWaysOverAPseudoTerminalAndReportsHangUp)
{
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  SerialTransport transport({::ptsname(master), 3000000});
  ASSERT_NO_THROW(transport.open());
  EXPECT_TRUE(transport.isLive());

  // Sensor → host: a response with every byte value that a cooked terminal would mangle.
  std::vector<std::uint8_t> sent;
  appendResponse(sent, true, 0x0D);
  sent.push_back(0x03); // ^C
  sent.push_back(0x0A); // \n
  ASSERT_EQ(::write(master, sent.data(), sent.size()), static_cast<ssize_t>(sent.size()));
  std::vector<std::uint8_t> received;
  std::uint8_t buffer[256];
  for (int i = 0; i < 50 && received.size() < sent.size(); ++i) {
    const auto r = transport.read(buffer, sizeof(buffer), milliseconds(20));
    received.insert(received.end(), buffer, buffer + r.size);
  }
  EXPECT_EQ(received, sent) << "raw mode: bytes unchanged";

  // Host → sensor: a command.
  const auto command = encodeCommand(Command::start_ranging);
  transport.write(command.data(), command.size());
  std::uint8_t echo[12] = {};
  std::size_t got = 0;
  for (int i = 0; i < 50 && got < sizeof(echo); ++i) {
    const ssize_t n = ::read(master, echo + got, sizeof(echo) - got);
    if (n > 0)
      got += static_cast<std::size_t>(n);
  }
  EXPECT_TRUE(std::equal(command.begin(), command.end(), echo));

  ::close(master); // the cable is pulled
  const std::string message =
      errorMessage<DeviceError>([&] { transport.read(buffer, sizeof(buffer), milliseconds(200)); });
  EXPECT_NE(message.find("device lost"), std::string::npos) << message;
}

TEST(Fx6UsbTransport, AMissingDeviceIsAClearDeviceError)
{
  UsbTransport transport({0xFFFF, 0xFFFE, 0, 0x81, 0x02});
  EXPECT_EQ(transport.describe(), "usb:ffff:fffe");
  const std::string message = errorMessage<DeviceError>([&] { transport.open(); });
  // Without a USB bus (containers) libusb cannot even start; either way the ids are named.
  EXPECT_NE(message.find("usb:ffff:fffe: "), std::string::npos) << message;
  EXPECT_TRUE(message.find("no such USB device") != std::string::npos ||
              message.find("cannot initialise libusb") != std::string::npos ||
              message.find("built without libusb") != std::string::npos)
      << message;
  EXPECT_FALSE(transport.isOpen());
}

TEST(Fx6UsbTransport, RequiresIdsAndEndpointsOfTheRightDirection)
{
  EXPECT_NE(errorMessage<InvalidParameter>([] { UsbTransport t({0, 0, 0, 0x81, 0x02}); })
                .find("not public"),
            std::string::npos);
  EXPECT_THROW(UsbTransport({1, 2, 0, 0x01, 0x02}), InvalidParameter);
  EXPECT_THROW(UsbTransport({1, 2, 0, 0x81, 0x82}), InvalidParameter);
}

TEST(Fx6UsbTransport, TheUdevRuleNamesTheIds)
{
  EXPECT_EQ(usbUdevRule(0x0403, 0x6001),
            "SUBSYSTEM==\"usb\", ATTRS{idVendor}==\"0403\", ATTRS{idProduct}==\"6001\", "
            "MODE=\"0660\", GROUP=\"plugdev\"");
}

TEST(Fx6Source, ParsesEveryKindOfSource)
{
  EXPECT_EQ(makeTransport("serial:/dev/ttyACM0")->describe(), "serial:/dev/ttyACM0");
  EXPECT_EQ(makeTransport("usb:403:6001")->describe(), "usb:0403:6001");
  EXPECT_EQ(makeTransport("sim")->describe(), "sim:boxes");
  EXPECT_EQ(makeTransport("sim:flat")->describe(), "sim:flat");
  EXPECT_NE(errorMessage<InvalidParameter>([] { makeTransport("usb"); }).find("usb:VID:PID"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([] { makeTransport("usb:xyz:1"); }).find("'xyz'"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([] { makeTransport("sim:moon"); })
                .find("scene = 'moon'; expected 'flat', 'boxes' or 'campus'"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([] { makeTransport("tcp:host"); })
                .find("expected serial:DEVICE"),
            std::string::npos);
  EXPECT_THROW(makeTransport("serial:"), InvalidParameter);
}

TEST(Fx6SimulatedTransport, AnswersCommandsAndStreamsAlternatingFrames)
{
  SimulatedTransport::Parameters p;
  p.realtime = false;
  SimulatedTransport sim(p);
  sim.open();
  StreamDecoder decoder;
  for (const Command c : {Command::stop_ranging, Command::rate_8hz}) {
    const auto bytes = encodeCommand(c);
    sim.write(bytes.data(), bytes.size());
    const auto events = readEvents(sim, decoder, 1);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_TRUE(events[0].positive);
  }
  EXPECT_EQ(sim.rateHz(), 8u);
  const auto start = encodeCommand(Command::start_ranging);
  sim.write(start.data(), 5); // commands may arrive split
  sim.write(start.data() + 5, start.size() - 5);
  const auto events = readEvents(sim, decoder, 7);
  ASSERT_GE(events.size(), 7u);
  EXPECT_TRUE(events[0].positive);
  EXPECT_EQ(events[1].type, MessageType::xy_data);
  EXPECT_EQ(events[1].frame_index, 0u);
  EXPECT_EQ(events[2].type, MessageType::xy_data);
  EXPECT_EQ(events[2].frame_index, 1u);
  for (std::size_t i = 3; i < 7; ++i) {
    ASSERT_EQ(events[i].outcome, DecodeOutcome::message);
    EXPECT_EQ(events[i].type, MessageType::ranging_data);
    EXPECT_EQ(events[i].frame_index, (i - 3) % 2);
    if (i > 3) { // virtual clock: one 8 Hz period between frames
      EXPECT_EQ(events[i].stamp_us - events[i - 1].stamp_us, 125000u);
    }
  }
  EXPECT_EQ(sim.commandsReceived(), 3u);
}

TEST(Fx6SimulatedTransport, AMuteDeviceSendsNothing)
{
  SimulatedTransport::Parameters p;
  p.realtime = false;
  p.respond_to_commands = false;
  SimulatedTransport sim(p);
  sim.open();
  const auto bytes = encodeCommand(Command::start_ranging);
  sim.write(bytes.data(), bytes.size());
  std::uint8_t buffer[64];
  EXPECT_EQ(sim.read(buffer, sizeof(buffer), milliseconds(1)).size, 0u);
  EXPECT_EQ(sim.commandsReceived(), 1u);
}

TEST(Fx6SimulatedTransport, RejectsAnUnknownRateAndAClosedRead)
{
  SimulatedTransport::Parameters p;
  p.rate_hz = 10;
  EXPECT_THROW(SimulatedTransport{p}, InvalidParameter);
  SimulatedTransport sim(SimulatedTransport::Parameters{});
  std::uint8_t buffer[8];
  EXPECT_THROW(sim.read(buffer, sizeof(buffer), milliseconds(1)), DeviceError);
}

namespace {

/** A short recording of the simulated FX6, as virtual-time chunks. */
void
recordSimulatedChunks(const fs::path& path)
{
  SimulatedTransport::Parameters p;
  p.realtime = false;
  RecordingTransport recorder(std::make_unique<SimulatedTransport>(p), path.string());
  recorder.open();
  const auto start = encodeCommand(Command::start_ranging);
  recorder.write(start.data(), start.size());
  std::vector<std::uint8_t> buffer(4096);
  for (int i = 0; i < 10; ++i)
    recorder.read(buffer.data(), buffer.size(), milliseconds(1));
  recorder.close();
}

} // namespace

TEST(Fx6ReplayTransport, ReportsMissingBadAndTruncatedFiles)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  EXPECT_THROW(ReplayTransport((dir / "missing.fx6raw").string()).open(), IoError);

  const fs::path bad = dir / "bad.fx6raw";
  std::ofstream(bad.string(), std::ios::binary) << "not a recording at all";
  const std::string bad_message =
      errorMessage<InvalidInput>([&] { ReplayTransport(bad.string()).open(); });
  EXPECT_NE(bad_message.find("not an FX6 raw stream"), std::string::npos) << bad_message;

  // A valid recording of one chunk, then cut inside the second chunk's payload.
  const fs::path path = dir / "cut.fx6raw";
  recordSimulatedChunks(path);
  ASSERT_TRUE(fs::exists(path)) << "renamed from .part on close";
  const auto full_size = fs::file_size(path);
  fs::resize_file(path, full_size - 100);
  ReplayTransport replay(path.string());
  replay.open();
  EXPECT_FALSE(replay.isLive());
  std::vector<std::uint8_t> buffer(100000);
  std::size_t total = 0;
  std::string message;
  try {
    for (int i = 0; i < 100; ++i)
      total += replay.read(buffer.data(), buffer.size(), milliseconds(1)).size;
  }
  catch (const InvalidInput& e) {
    message = e.message();
  }
  EXPECT_NE(message.find("cut.fx6raw: chunk at byte offset "), std::string::npos) << message;
  EXPECT_NE(message.find("truncated (payload "), std::string::npos) << message;
  EXPECT_GT(total, 0u) << "chunks before the damage are delivered";
}


TEST(Fx6ReplayTransport, RealTimeReplayShortensAnHourLongGapInTheTimestamps)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const fs::path path = dir / "stream.fx6raw";
  recordSimulatedChunks(path);
  // Move every chunk after the third an hour later: chunk headers are stamp (u64 LE), size (u32 LE), …
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  std::uint64_t offset = raw_stream_header_size;
  const auto file_size = fs::file_size(path);
  for (int chunk = 0; offset + raw_chunk_header_size <= file_size; ++chunk) {
    std::uint8_t header[raw_chunk_header_size];
    file.seekg(static_cast<std::streamoff>(offset));
    file.read(reinterpret_cast<char*>(header), sizeof(header));
    std::uint64_t stamp = 0;
    std::uint32_t size = 0;
    for (int b = 7; b >= 0; --b)
      stamp = stamp << 8 | header[b];
    for (int b = 3; b >= 0; --b)
      size = size << 8 | header[8 + b];
    if (chunk >= 3) {
      stamp += 3600ull * 1000000ull;
      for (int b = 0; b < 8; ++b)
        header[b] = static_cast<std::uint8_t>(stamp >> (8 * b));
      file.seekp(static_cast<std::streamoff>(offset));
      file.write(reinterpret_cast<const char*>(header), sizeof(header));
    }
    offset += raw_chunk_header_size + size;
  }
  file.close();

  // Without the cap this would sleep for an hour (and the test time out).
  ReplayTransport replay(path.string(), true);
  replay.open();
  std::vector<std::uint8_t> buffer(100000);
  std::size_t total = 0;
  for (int i = 0; i < 100000; ++i) {
    const Transport::ReadResult r = replay.read(buffer.data(), buffer.size(), milliseconds(50));
    total += r.size;
    if (r.end_of_stream)
      break;
  }
  EXPECT_EQ(replay.shortenedGaps(), 1u);
  EXPECT_GT(total, 0u);
}
