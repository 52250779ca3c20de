// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/recording.h>
#include <pcl_terrain/grabber/simulated_transport.h>

#include <scratch_directory.h>
#include <test_clouds.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

using namespace pcl_terrain;
using namespace pcl_terrain::fx6;
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using pcl_terrain_test::samePointBits;
using std::chrono::milliseconds;

namespace {

// Collects what a grabber delivers, thread-safely.
struct Collector {
  std::mutex mutex;
  std::vector<Cloud::ConstPtr> clouds;
  std::vector<Images::ConstPtr> images;
  std::vector<std::string> errors;

  explicit Collector(Fx6Grabber& grabber)
  {
    std::function<Fx6Grabber::sig_cb_fx6_point_cloud> on_cloud = [this](const Cloud::ConstPtr& c) {
      std::lock_guard<std::mutex> lock(mutex);
      clouds.push_back(c);
    };
    std::function<Fx6Grabber::sig_cb_fx6_images> on_images = [this](const Images::ConstPtr& i) {
      std::lock_guard<std::mutex> lock(mutex);
      images.push_back(i);
    };
    std::function<Fx6Grabber::sig_cb_fx6_error> on_error = [this](const std::string& e) {
      std::lock_guard<std::mutex> lock(mutex);
      errors.push_back(e);
    };
    grabber.registerCallback(on_cloud);
    grabber.registerCallback(on_images);
    grabber.registerCallback(on_error);
  }

  std::size_t
  count()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return clouds.size();
  }
};

// Waits (bounded) until `done()`; returns whether it happened.
template <typename F>
bool
waitFor(F done, std::chrono::seconds limit = std::chrono::seconds(20))
{
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline)
      return false;
    std::this_thread::sleep_for(milliseconds(2));
  }
  return true;
}

SimulatedTransport::Parameters
fastSim()
{
  SimulatedTransport::Parameters p;
  p.realtime = false;
  p.start_stamp_us = 1700000000000000ull;
  return p;
}

bool
sameBits(const Cloud& a, const Cloud& b)
{
  return a.width == b.width && a.height == b.height && a.header.stamp == b.header.stamp &&
         a.is_dense == b.is_dense &&
         samePointBits(a, b);
}

// Records `frames` frames of a fast simulator into `dir`; returns the live clouds.
std::vector<Cloud::ConstPtr>
recordFast(const fs::path& dir, std::size_t frames, Fx6Grabber::Statistics* statistics = nullptr)
{
  auto sim = fastSim();
  sim.disconnect_after_frames = frames; // a deterministic end of the live stream
  Fx6Grabber::Parameters parameters;
  parameters.geometry = sim.geometry;
  Fx6Grabber grabber(std::make_unique<RecordingTransport>(std::make_unique<SimulatedTransport>(sim),
                                                          (dir / raw_stream_file_name).string()),
                     parameters);
  Collector collector(grabber);
  grabber.start();
  EXPECT_TRUE(waitFor([&] { return !grabber.isRunning(); }));
  grabber.stop();
  if (statistics)
    *statistics = grabber.getStatistics();
  RecordingInfo info;
  info.source = "sim:boxes";
  info.geometry = parameters.geometry;
  writeRecordingInfo(dir.string(), info);
  return collector.clouds;
}

} // namespace

TEST(Fx6Grabber, StreamsTheSimulatedSensorAt16HzOntoTheScene)
{
  SimulatedTransport::Parameters sim; // real time, boxes scene
  const SimulatedTransport oracle(sim);
  Fx6Grabber grabber(std::make_unique<SimulatedTransport>(sim));
  EXPECT_EQ(grabber.getName(), "Fx6Grabber");
  EXPECT_TRUE(grabber.providesCallback<Fx6Grabber::sig_cb_fx6_point_cloud>());
  Collector collector(grabber);
  grabber.start();
  EXPECT_TRUE(grabber.isRunning());
  std::this_thread::sleep_for(milliseconds(2500));
  const float fps = grabber.getFramesPerSecond();
  grabber.stop();
  EXPECT_FALSE(grabber.isRunning());
  const std::size_t frames = collector.count();
  std::this_thread::sleep_for(milliseconds(100));
  EXPECT_EQ(collector.count(), frames) << "no callback after stop() returned";

  const auto& simulator = dynamic_cast<const SimulatedTransport&>(grabber.transport());
  EXPECT_FALSE(simulator.isRanging()) << "stop ranging was sent";
  EXPECT_FALSE(simulator.isOpen());
  EXPECT_GE(frames, 16u);
  EXPECT_NEAR(fps, 16.0f, 3.0f);
  const auto stats = grabber.getStatistics();
  EXPECT_EQ(stats.frames_received, frames);
  EXPECT_EQ(stats.frames_dropped, 0u);
  EXPECT_EQ(stats.messages_corrupt, 0u);

  ASSERT_EQ(collector.images.size(), frames);
  std::size_t valid = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const Cloud& cloud = *collector.clouds[f];
    ASSERT_EQ(cloud.width, columns);
    ASSERT_EQ(cloud.height, rows);
    EXPECT_EQ(cloud.header.frame_id, "laser3d");
    EXPECT_EQ(cloud.header.stamp, collector.images[f]->stamp_us);
    if (f > 0) {
      EXPECT_GT(cloud.header.stamp, collector.clouds[f - 1]->header.stamp);
    }
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = cloud.points[i];
      const float image_range = collector.images[f]->range_m.data()[i];
      if (!std::isfinite(p.x)) {
        EXPECT_TRUE(std::isnan(image_range));
        continue;
      }
      ++valid;
      const Eigen::Vector3f v = p.getVector3fMap();
      float intensity = 0.0f;
      const float expected = oracle.castRay(v.normalized(), intensity);
      ASSERT_TRUE(std::isfinite(expected));
      EXPECT_NEAR(v.norm(), expected, 0.0021f) << "4 mm quantization";
      EXPECT_NEAR(p.intensity, intensity, 1.0f / 4096.0f);
      EXPECT_FLOAT_EQ(image_range, v.norm());
    }
  }
  EXPECT_GT(valid, frames * 1000) << "most beams hit the ground or a box";
}

TEST(Fx6Grabber, ReplayReproducesTheRecordingBitExactly)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  Fx6Grabber::Statistics live_stats;
  const auto live = recordFast(dir, 40, &live_stats);
  ASSERT_EQ(live.size(), 40u);

  Fx6ReplayGrabber replay(dir.string());
  EXPECT_EQ(replay.getName(), "Fx6ReplayGrabber");
  Collector collector(replay);
  replay.start();
  ASSERT_TRUE(waitFor([&] { return !replay.isRunning(); })) << "a replay ends by itself";
  replay.stop();
  EXPECT_FALSE(replay.hasError());
  ASSERT_EQ(collector.clouds.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i)
    EXPECT_TRUE(sameBits(*collector.clouds[i], *live[i])) << "frame " << i;
  EXPECT_EQ(replay.getStatistics().frames_received, live_stats.frames_received);
  EXPECT_EQ(replay.getStatistics().frames_dropped, live_stats.frames_dropped);
  EXPECT_NEAR(replay.getFramesPerSecond(), 16.0f, 1e-3f) << "from the recorded stamps";
}

TEST(Fx6Grabber, ATruncatedRecordingEndsWithAnErrorNamingTheOffset)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  recordFast(dir, 20);
  const fs::path stream = dir / raw_stream_file_name;
  fs::resize_file(stream, fs::file_size(stream) / 2);

  Fx6ReplayGrabber replay(dir.string());
  Collector collector(replay);
  replay.start();
  ASSERT_TRUE(waitFor([&] { return !replay.isRunning(); })) << "no hang";
  ASSERT_EQ(collector.errors.size(), 1u);
  EXPECT_NE(collector.errors[0].find("stream.fx6raw: chunk at byte offset "), std::string::npos)
      << collector.errors[0];
  EXPECT_NE(collector.errors[0].find("truncated"), std::string::npos);
  EXPECT_TRUE(replay.hasError());
  EXPECT_THROW(replay.rethrowError(), InvalidInput);
  EXPECT_GT(collector.clouds.size(), 3u) << "frames before the damage are delivered";
  EXPECT_LT(collector.clouds.size(), 20u);
  replay.stop();
}

TEST(Fx6Grabber, ADeviceLostMidStreamEndsTheStreamWithAnError)
{
  auto sim = fastSim();
  sim.disconnect_after_frames = 10;
  Fx6Grabber grabber(std::make_unique<SimulatedTransport>(sim));
  Collector collector(grabber);
  grabber.start();
  ASSERT_TRUE(waitFor([&] { return !grabber.isRunning(); })) << "no hang";
  EXPECT_EQ(collector.count(), 10u);
  ASSERT_EQ(collector.errors.size(), 1u);
  EXPECT_NE(collector.errors[0].find("sim:boxes: device lost"), std::string::npos)
      << collector.errors[0];
  EXPECT_THROW(grabber.rethrowError(), DeviceError);
  grabber.stop(); // joins, does not try to talk to the lost device
  EXPECT_FALSE(grabber.isRunning());
}

TEST(Fx6Grabber, AMuteSensorFailsStartAfterThreeAttempts)
{
  auto sim = fastSim();
  sim.respond_to_commands = false;
  Fx6Grabber::Parameters parameters;
  parameters.command_timeout = milliseconds(30);
  Fx6Grabber grabber(std::make_unique<SimulatedTransport>(sim), parameters);
  try {
    grabber.start();
    FAIL() << "expected DeviceError";
  }
  catch (const DeviceError& e) {
    EXPECT_NE(e.message().find("no positive response to 'stop ranging' after 3 attempts"),
              std::string::npos)
        << e.message();
  }
  EXPECT_FALSE(grabber.isRunning());
  const auto& simulator = dynamic_cast<const SimulatedTransport&>(grabber.transport());
  EXPECT_EQ(simulator.commandsReceived(), 3u);
  EXPECT_FALSE(simulator.isOpen()) << "start() closes what it opened when it fails";
}

TEST(Fx6Grabber, CountsCorruptAndDroppedFramesExactly)
{
  auto sim = fastSim();
  sim.corrupt_every_n_frames = 5;
  sim.drop_every_n_frames = 7;
  sim.disconnect_after_frames = 70;
  Fx6Grabber grabber(std::make_unique<SimulatedTransport>(sim));
  Collector collector(grabber);
  grabber.start();
  ASSERT_TRUE(waitFor([&] { return !grabber.isRunning(); }));
  grabber.stop();

  // The oracle: frame k (1-based) is dropped if k % 7 == 0, else corrupted if k % 5 == 0; the
  // grabber sees a gap whenever two delivered frames have the same index.
  std::uint64_t corrupt = 0, received = 0, gaps = 0;
  int last_index = -1;
  for (std::uint64_t k = 1; k <= 70; ++k) {
    if (k % 7 == 0)
      continue;
    if (k % 5 == 0) {
      ++corrupt;
      continue;
    }
    const int index = static_cast<int>((k - 1) % 2);
    gaps += index == last_index;
    last_index = index;
    ++received;
  }
  const auto stats = grabber.getStatistics();
  EXPECT_EQ(stats.frames_received, received);
  EXPECT_EQ(collector.count(), received);
  EXPECT_EQ(stats.crc_errors, corrupt);
  EXPECT_EQ(stats.messages_corrupt, corrupt);
  EXPECT_EQ(stats.frames_dropped, gaps);
}

TEST(Fx6Grabber, ValidatesItsParameters)
{
  EXPECT_THROW(Fx6Grabber(nullptr), InvalidParameter);
  Fx6Grabber::Parameters parameters;
  parameters.rate_hz = 12;
  EXPECT_THROW(Fx6Grabber(std::make_unique<SimulatedTransport>(fastSim()), parameters),
               InvalidParameter);
  parameters = {};
  parameters.command_attempts = 0;
  EXPECT_THROW(Fx6Grabber(std::make_unique<SimulatedTransport>(fastSim()), parameters),
               InvalidParameter);
  Fx6Grabber grabber(std::make_unique<SimulatedTransport>(fastSim()));
  EXPECT_THROW(grabber.setFrameRate(4), InvalidParameter);
  grabber.setFrameRate(8);
  EXPECT_EQ(grabber.getFrameRate(), 8u);
  EXPECT_FLOAT_EQ(grabber.getFramesPerSecond(), 0.0f);
}

TEST(Fx6Grabber, SetsTheFrameRateOnTheSensorWhileRunning)
{
  Fx6Grabber grabber(std::make_unique<SimulatedTransport>(fastSim()));
  grabber.start();
  grabber.setFrameRate(8);
  EXPECT_TRUE(grabber.isRunning());
  const auto& simulator = dynamic_cast<const SimulatedTransport&>(grabber.transport());
  EXPECT_EQ(simulator.rateHz(), 8u);
  grabber.stop();
}

TEST(Fx6ReplayGrabber, AMissingRecordingIsAnIoError)
{
  EXPECT_THROW(Fx6ReplayGrabber("/nonexistent/recording"), IoError);
}
