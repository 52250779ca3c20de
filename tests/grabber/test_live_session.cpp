// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// LiveSession through the transport seam: the simulated FX6 as fast as it can be read, lost
// mid-stream, and the accounting of every frame.
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/live_session.h>
#include <pcl_terrain/grabber/simulated_transport.h>
#include <pcl_terrain/io/world_reader.h>

#include "campus_drive.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <thread>

namespace {

using namespace pcl_terrain;
using pcl_terrain_test::CampusDrive;
using pcl_terrain_test::errorMessage;

std::unique_ptr<Fx6Grabber>
simulatedGrabber(std::uint64_t disconnect_after_frames = 0)
{
  fx6::SimulatedTransport::Parameters sim;
  sim.scene = fx6::builtinScene("boxes");
  sim.realtime = false; // as fast as read: the pipeline falls behind and frames must be dropped
  sim.disconnect_after_frames = disconnect_after_frames;
  return std::make_unique<Fx6Grabber>(std::make_unique<fx6::SimulatedTransport>(sim));
}

SpatioTemporalPipeline
campusPipeline()
{
  const CampusDrive& campus = CampusDrive::get();
  TerrainClassifier classifier(campus.lidar_forest);
  classifier.setSpatialModel(campus.spatial);
  return SpatioTemporalPipeline(campus.config, classifier);
}

void
waitUntil(const std::function<bool()>& done)
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

TEST(LiveSession, AccountsForEveryFrameWhenThePipelineFallsBehind)
{
  auto grabber = simulatedGrabber();
  SpatioTemporalPipeline pipeline = campusPipeline();
  LiveSessionParameters parameters;
  parameters.queue_capacity = 1;
  parameters.view_every = 2;
  // Falling behind is made certain by counting, not by racing the clock (under ASan the pipeline
  // is slower than any fixed sleep): the worker holds its first frame until the grabber has
  // annotated three more, and the renderer holds its first view until the worker has finished
  // view_every more frames, one of which is due for a view while the renderer is busy.
  std::atomic<std::uint64_t> annotated{0};
  std::atomic<std::uint64_t> frames_begun{0};
  parameters.annotate = [&](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) {
    LiveFrame frame = staticSensorAnnotator()(cloud);
    ++annotated;
    return frame;
  };
  bool first_frame = true; // the worker's thread only
  parameters.images = [&](const LiveFrame&) {
    ++frames_begun;
    if (first_frame) {
      first_frame = false;
      // The grabber annotates a frame only after it queued the one before: of the next three,
      // the first two are queued while this frame is held, and the second drops the first.
      const std::uint64_t held_at = annotated.load();
      waitUntil([&] { return annotated.load() >= held_at + 3; });
    }
    return cv::Mat();
  };
  std::atomic<int> views{0};
  bool first_view = true; // the view thread only
  std::atomic<bool> first_view_released{false};
  LiveSession session(*grabber, pipeline, parameters, [&](const LiveView& view) {
    EXPECT_TRUE(view.map != nullptr);
    EXPECT_EQ(view.result.classification.cellwise.size(), static_cast<std::size_t>(view.result.lidar.grid.size()));
    if (first_view) {
      first_view = false;
      // The worker begins a frame when the one before is done: view_every frames after this
      // view's are done once view_every + 1 more have begun.
      const std::uint64_t busy_from = frames_begun.load();
      waitUntil([&] { return frames_begun.load() >= busy_from + parameters.view_every + 1; });
      first_view_released = true;
    }
    ++views;
  });
  session.start();
  // The grabber outruns a loaded worker: 200 frames can arrive before the renderer lets go of its
  // first view, and stopping then would end the frames it waits for. So stop only after both.
  waitUntil([&] { return session.status().received >= 200 && first_view_released.load(); });
  session.stop();
  const LiveReport report = session.report();
  const LiveStatus& s = report.status;
  ASSERT_GE(s.received, 200u);
  EXPECT_EQ(s.queued, 0u);
  EXPECT_EQ(s.received, s.processed + s.failed + s.dropped);
  EXPECT_GT(s.dropped, 0u) << "frames came while the worker held its first one, with a queue of one";
  EXPECT_EQ(s.failed, 0u);
  EXPECT_EQ(static_cast<std::uint64_t>(views.load()), s.views_rendered);
  EXPECT_EQ(s.views_rendered + s.views_skipped, s.processed / 2);
  EXPECT_GT(s.views_skipped, 0u) << "a view fell due while the renderer held its first one";
  EXPECT_TRUE(report.stream_error.empty()) << report.stream_error;
  ASSERT_TRUE(pipeline.hasMap());
  EXPECT_GT(pipeline.map().observations().maxCoeff(), 0u);
  ASSERT_EQ(report.stages.size(), 11u);
  EXPECT_EQ(report.stages[9].first, "objects"); // zero without an object stage: the stage list is fixed
  EXPECT_EQ(report.stages.back().first, "total");
  const StageSummary& total = report.stages.back().second;
  EXPECT_GT(total.median_ms, 0.0);
  EXPECT_GE(total.p99_ms, total.median_ms);
  EXPECT_GT(report.rss_peak_kb, 0u);
  EXPECT_GE(report.rss_peak_kb, report.rss_end_kb);
}

TEST(LiveSession, ADeviceLostMidStreamEndsTheStreamAndKeepsTheMapSoFar)
{
  auto grabber = simulatedGrabber(30);
  SpatioTemporalPipeline pipeline = campusPipeline();
  LiveSessionParameters parameters;
  parameters.queue_capacity = 64; // nothing dropped: every frame before the loss reaches the map
  LiveSession session(*grabber, pipeline, parameters);
  session.start();
  waitUntil([&] { return !session.streaming(); });
  EXPECT_FALSE(session.streaming());
  session.stop();
  const LiveReport report = session.report();
  EXPECT_NE(report.stream_error.find("device lost (simulated disconnect after 30"), std::string::npos) << report.stream_error;
  EXPECT_EQ(report.status.received, 30u);
  EXPECT_EQ(report.status.processed, 30u);
  EXPECT_EQ(report.status.dropped, 0u);
  ASSERT_TRUE(pipeline.hasMap());
  EXPECT_GT(pipeline.map().observations().maxCoeff(), 0u);
}

TEST(LiveSession, AFrameThePipelineRejectsIsCountedAndTheMapSurvivesIt)
{
  auto grabber = simulatedGrabber(20);
  SpatioTemporalPipeline pipeline = campusPipeline();
  LiveSessionParameters parameters;
  parameters.queue_capacity = 64;
  // Frame 5 arrives with a broken pose (NaN): the map cannot place it.
  parameters.annotate = [](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) {
    LiveFrame frame = staticSensorAnnotator()(cloud);
    frame.map_T_sensor = fx6::SimulatedTransport::defaultPose().cast<double>();
    if (frame.sequence == 5)
      frame.map_T_sensor.translation().x() = std::numeric_limits<double>::quiet_NaN();
    return frame;
  };
  LiveSession session(*grabber, pipeline, parameters);
  session.start();
  waitUntil([&] { return !session.streaming(); });
  session.stop();
  const LiveReport report = session.report();
  EXPECT_EQ(report.status.received, 20u);
  EXPECT_EQ(report.status.failed, 1u);
  EXPECT_EQ(report.status.processed, 19u);
  EXPECT_FALSE(report.last_failure.empty());
  ASSERT_TRUE(pipeline.hasMap());
  EXPECT_GE(pipeline.map().observations().maxCoeff(), 10u);
}

TEST(LiveSession, RefusesBadParametersAndASecondStart)
{
  auto grabber = simulatedGrabber();
  SpatioTemporalPipeline pipeline = campusPipeline();
  LiveSessionParameters no_queue;
  no_queue.queue_capacity = 0;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { LiveSession(*grabber, pipeline, no_queue); }),
            "[pcl_terrain::LiveSession] queue_capacity = 0; expected >= 1");
  LiveSessionParameters views_without_callback;
  views_without_callback.view_every = 8;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { LiveSession(*grabber, pipeline, views_without_callback); }),
            "[pcl_terrain::LiveSession] view_every = 8 without a view callback; expected a callback or view_every = 0");
  LiveSession session(*grabber, pipeline, LiveSessionParameters());
  session.start();
  EXPECT_EQ(errorMessage<InvalidInput>([&] { session.start(); }),
            "[pcl_terrain::LiveSession::start] already started; a session runs once");
  session.stop();
}

TEST(LiveSession, SimulatedWorldAnnotatorPlacesFrameNAtTheSimulatorsPoseWithTheRobotsOdometry)
{
  fx6::SimulatedWorld world;
  world.world = std::make_shared<const simulation::World>(
      io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default/world.yaml"));
  world.world_T_lidar = [](std::uint64_t frame) {
    return Eigen::Isometry3f(Eigen::Translation3f(0.5f * static_cast<float>(frame), 1.0f, 0.5f));
  };
  world.robot = [](std::uint64_t frame) {
    simulation::RobotState state;
    state.true_pose = {0.5 * static_cast<double>(frame), 1.0, 0.25};
    state.odometry = {0.5 * static_cast<double>(frame) + 0.1, 0.9, 0.2};
    return state;
  };
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  cloud->header.seq = 4;
  cloud->header.stamp = 2'500'000;
  const LiveFrame frame = simulatedWorldAnnotator(world)(cloud);
  EXPECT_EQ(frame.sequence, 4u);
  EXPECT_DOUBLE_EQ(frame.stamp_s, 2.5);
  EXPECT_TRUE(frame.map_T_sensor.translation().isApprox(Eigen::Vector3d(2.0, 1.0, 0.5)));
  ASSERT_TRUE(frame.true_pose && frame.odometry);
  EXPECT_TRUE(frame.true_pose->isApprox(Pose2d(2.0, 1.0, 0.25)));
  EXPECT_TRUE(frame.odometry->isApprox(Pose2d(2.1, 0.9, 0.2)));
  EXPECT_TRUE(frame.image.empty()); // images come from the camera, on the worker

  world.robot = nullptr; // a world without a trajectory has no robot
  EXPECT_FALSE(simulatedWorldAnnotator(world)(cloud).odometry);
}

TEST(LiveSession, SimulatedCameraRendersEveryNthFrameOnly)
{
  fx6::SimulatedWorld world;
  world.world = std::make_shared<const simulation::World>(
      io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default/world.yaml"));
  const CameraModel camera = simulatedCamera();
  const LiveImageSource images = simulatedCameraImages(world, camera, 4);
  LiveFrame frame;
  frame.map_T_sensor = fx6::SimulatedTransport::defaultPose().cast<double>();
  for (const std::uint64_t sequence : {0u, 4u, 8u}) {
    frame.sequence = sequence;
    const cv::Mat image = images(frame);
    EXPECT_EQ(image.cols, camera.width) << sequence;
    EXPECT_EQ(image.rows, camera.height) << sequence;
    EXPECT_EQ(image.type(), CV_8UC3);
  }
  for (const std::uint64_t sequence : {1u, 3u, 5u}) {
    frame.sequence = sequence;
    EXPECT_TRUE(images(frame).empty()) << sequence;
  }
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { simulatedCameraImages(world, camera, 0); }),
            "[pcl_terrain::simulatedCameraImages] image_every = 0; expected >= 1");
}

} // namespace
