// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/live_session.h>
#include <pcl_terrain/grabber/simulated_transport.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include <sys/resource.h>
#include <unistd.h>

namespace pcl_terrain {

namespace {

constexpr const char* where = "pcl_terrain::LiveSession";

/** The stages of SpatioTemporalTimes in report order, and how to read each. */
const std::vector<std::pair<std::string, double (*)(const SpatioTemporalTimes&)>>&
stageReaders()
{
  static const std::vector<std::pair<std::string, double (*)(const SpatioTemporalTimes&)>> readers{
      {"filter", [](const SpatioTemporalTimes& t) { return t.lidar.filter_ms; }},
      {"ground", [](const SpatioTemporalTimes& t) { return t.lidar.ground_ms; }},
      {"grid", [](const SpatioTemporalTimes& t) { return t.lidar.grid_ms; }},
      {"features", [](const SpatioTemporalTimes& t) { return t.lidar.features_ms; }},
      {"forest", [](const SpatioTemporalTimes& t) { return t.forest_ms; }},
      {"camera", [](const SpatioTemporalTimes& t) { return t.camera_ms; }},
      {"crf", [](const SpatioTemporalTimes& t) { return t.crf_ms; }},
      {"map", [](const SpatioTemporalTimes& t) { return t.map_ms; }},
      {"elevation", [](const SpatioTemporalTimes& t) { return t.elevation_ms; }},
      {"objects", [](const SpatioTemporalTimes& t) { return t.objects_ms; }},
      {"total", [](const SpatioTemporalTimes& t) { return t.total(); }}};
  return readers;
}

StageSummary
summarize(std::vector<float> values)
{
  StageSummary summary;
  if (values.empty())
    return summary;
  std::sort(values.begin(), values.end());
  // Nearest-rank percentiles: the smallest value with at least p % of the values at or below it.
  const auto rank = [&](double p) {
    const auto r = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::min(values.size(), std::max<std::size_t>(r, 1)) - 1];
  };
  summary.median_ms = rank(0.5);
  summary.p99_ms = rank(0.99);
  double sum = 0.0;
  for (const float v : values)
    sum += v;
  summary.mean_ms = sum / static_cast<double>(values.size());
  return summary;
}

/** The message of an exception: ours without the source location, any other's what(). */
std::string
messageOf(const std::exception& error)
{
  const auto* ours = dynamic_cast<const Error*>(&error);
  return ours != nullptr ? ours->message() : error.what();
}

/** Resident set size now, KiB (/proc/self/statm), 0 where unavailable. */
std::uint64_t
residentKb()
{
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages))
    return 0;
  return resident_pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE)) / 1024;
}

/** Peak resident set size of the process, KiB. */
std::uint64_t
peakResidentKb()
{
  struct rusage usage {};
  return ::getrusage(RUSAGE_SELF, &usage) == 0 ? static_cast<std::uint64_t>(usage.ru_maxrss) : 0;
}

/** User + system CPU time of the process so far, seconds. */
double
cpuSeconds()
{
  struct rusage usage {};
  if (::getrusage(RUSAGE_SELF, &usage) != 0)
    return 0.0;
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

} // namespace

LiveFrameAnnotator
staticSensorAnnotator()
{
  return [](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) {
    LiveFrame frame;
    frame.cloud = cloud;
    frame.stamp_s = static_cast<double>(cloud->header.stamp) * 1e-6;
    frame.sequence = cloud->header.seq;
    return frame;
  };
}

CameraModel
simulatedCamera()
{
  CameraModel camera = simulation::DriveSimulationParameters::defaultCamera();
  camera.camera_T_lidar = simulation::SensorRig{}.cameraTLidar();
  return camera;
}

LiveFrameAnnotator
simulatedWorldAnnotator(const fx6::SimulatedWorld& world)
{
  return [world](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) {
    LiveFrame frame = staticSensorAnnotator()(cloud);
    frame.map_T_sensor = (world.world_T_lidar ? world.world_T_lidar(frame.sequence)
                                              : fx6::SimulatedTransport::defaultPose())
                             .cast<double>();
    if (world.robot) {
      const simulation::RobotState robot = world.robot(frame.sequence);
      frame.true_pose = Pose2d(robot.true_pose.x, robot.true_pose.y, robot.true_pose.yaw);
      frame.odometry = Pose2d(robot.odometry.x, robot.odometry.y, robot.odometry.yaw);
    }
    return frame;
  };
}

LiveImageSource
simulatedCameraImages(const fx6::SimulatedWorld& world,
                      const CameraModel& camera,
                      unsigned image_every,
                      simulation::Lighting lighting)
{
  if (image_every < 1)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulatedCameraImages] image_every = 0; expected >= 1");
  auto renderer = std::make_shared<const simulation::CameraRenderer>(*world.world, camera, lighting);
  const Eigen::Isometry3d lidar_T_camera = camera.camera_T_lidar.inverse();
  // The renderer refers to the world: the lambda keeps both alive.
  return [world = world.world, renderer, lidar_T_camera, image_every](const LiveFrame& frame) {
    if (frame.sequence % image_every != 0)
      return cv::Mat();
    return renderer->render(frame.map_T_sensor * lidar_T_camera, frame.stamp_s, static_cast<std::uint32_t>(frame.sequence)).image;
  };
}

void
LiveSessionParameters::validate(const std::string& prefix) const
{
  if (queue_capacity < 1)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << prefix << "queue_capacity = " << queue_capacity
                                            << "; expected >= 1");
}

LiveSession::LiveSession(Fx6Grabber& grabber,
                         SpatioTemporalPipeline& pipeline,
                         LiveSessionParameters parameters,
                         ViewCallback view,
                         LocalizationRun* localization)
: grabber_(grabber), pipeline_(pipeline), parameters_(std::move(parameters)), view_(std::move(view)),
  localization_(localization), stage_ms_(stageReaders().size())
{
  parameters_.validate();
  if (parameters_.view_every > 0 && !view_)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] view_every = " << parameters_.view_every
                                            << " without a view callback; expected a callback or view_every = 0");
  if (!parameters_.annotate)
    parameters_.annotate = staticSensorAnnotator();
}

LiveSession::~LiveSession() noexcept
{
  try {
    stop();
  }
  catch (...) {
    // Joining may throw std::system_error; nothing may escape a destructor.
  }
}

void
LiveSession::start()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (started_)
      PCL_TERRAIN_THROW(InvalidInput, "[" << where << "::start] already started; a session runs once");
    started_ = true;
    stopping_ = false;
    start_time_ = std::chrono::steady_clock::now();
    rss_start_kb_ = residentKb();
    cpu_start_s_ = cpuSeconds();
  }
  worker_ = std::thread(&LiveSession::work, this);
  if (view_)
    viewer_ = std::thread(&LiveSession::renderViews, this);
  std::function<Fx6Grabber::sig_cb_fx6_point_cloud> on_cloud =
      [this](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) { enqueue(cloud); };
  cloud_connection_ = grabber_.registerCallback(on_cloud);
  try {
    grabber_.start();
  }
  catch (...) {
    stop();
    throw;
  }
}

void
LiveSession::stop()
{
  grabber_.stop(); // no callback runs after this returns
  cloud_connection_.disconnect();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!started_ || ended_)
      return;
    stopping_ = true;
  }
  queue_changed_.notify_all();
  if (worker_.joinable())
    worker_.join();
  if (viewer_.joinable())
    viewer_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  end_time_ = std::chrono::steady_clock::now();
  rss_end_kb_ = residentKb();
  cpu_end_s_ = cpuSeconds();
  ended_ = true;
}

bool
LiveSession::streaming() const
{
  return grabber_.isRunning();
}

void
LiveSession::enqueue(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud)
{
  LiveFrame frame = parameters_.annotate(cloud);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++received_;
    if (queue_.size() >= parameters_.queue_capacity) {
      // The pipeline fell behind: the oldest frame goes, so the map keeps up with the robot.
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(std::move(frame));
  }
  queue_changed_.notify_one();
}

void
LiveSession::work()
{
  for (;;) {
    LiveFrame frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      queue_changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) {
        worker_done_ = true; // stopping, and everything queued is done
        mailbox_changed_.notify_all();
        return;
      }
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    SpatioTemporalFrame result;
    try {
      if (parameters_.images && frame.image.empty())
        frame.image = parameters_.images(frame);
      result = pipeline_.process(frame.cloud, frame.map_T_sensor, frame.stamp_s, frame.image, parameters_.camera);
    }
    catch (const std::exception& error) {
      // A bad frame is counted and skipped; the map built so far survives it (and the worker too).
      std::lock_guard<std::mutex> lock(mutex_);
      ++failed_;
      last_failure_ = messageOf(error);
      continue;
    }
    std::optional<LocalizationFrameRecord> localized = localize(frame, result);
    std::unique_lock<std::mutex> lock(mutex_);
    ++processed_;
    record(result);
    const bool view_due = parameters_.view_every > 0 && processed_ % parameters_.view_every == 0;
    if (!view_due)
      continue;
    if (view_busy_ || mailbox_) {
      ++views_skipped_;
      continue;
    }
    const LiveStatus status = statusLocked();
    lock.unlock();
    // The copy is taken here, between two frames: the view thread never sees a map being updated.
    auto map = std::make_shared<const TerrainMap>(pipeline_.map());
    Particles particles = localization_ ? localization_->filter().particles() : Particles();
    lock.lock();
    mailbox_ = LiveView{std::move(frame), std::move(result), std::move(map), status, std::move(localized), std::move(particles)};
    lock.unlock();
    mailbox_changed_.notify_one();
  }
}

void
LiveSession::renderViews()
{
  for (;;) {
    LiveView view;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      mailbox_changed_.wait(lock, [this] { return mailbox_.has_value() || worker_done_; });
      if (!mailbox_) {
        lock.unlock();
        // Freed on this thread: a renderer the callback holds must die where it was made (VTK).
        view_ = ViewCallback();
        return;
      }
      view = std::move(*mailbox_);
      mailbox_.reset();
      view_busy_ = true;
    }
    std::string error;
    try {
      view_(view);
    }
    catch (const std::exception& e) {
      // A view that cannot be written (disk full) must not end the mapping: counted, reported.
      error = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    view_busy_ = false;
    if (error.empty())
      ++views_rendered_;
    else {
      ++views_failed_;
      last_view_error_ = error;
    }
  }
}

std::optional<LocalizationFrameRecord>
LiveSession::localize(const LiveFrame& frame, const SpatioTemporalFrame& result)
{
  if (!localization_)
    return std::nullopt;
  LocalizationFrameInput input;
  input.camera = parameters_.camera;
  // Without odometry the run rejects the frame with its own message (a non-finite pose).
  input.odometry = frame.odometry.value_or(Pose2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  input.true_pose = frame.true_pose;
  input.robot_T_lidar = parameters_.robot_T_lidar;
  try {
    LocalizationFrameRecord record = localization_->process(input, result.lidar, result.classification);
    std::lock_guard<std::mutex> lock(mutex_);
    ++localized_;
    return record;
  }
  catch (const std::exception& error) {
    // The frame is mapped all the same; the filter is unchanged by a frame it rejects.
    std::lock_guard<std::mutex> lock(mutex_);
    ++localization_failed_;
    last_localization_failure_ = messageOf(error);
    return std::nullopt;
  }
}

void
LiveSession::record(const SpatioTemporalFrame& result)
{
  last_times_ = result.times;
  const auto& readers = stageReaders();
  for (std::size_t s = 0; s < readers.size(); ++s)
    stage_ms_[s].push_back(static_cast<float>(readers[s].second(result.times)));
  if (!result.objects)
    return;
  const auto classes = static_cast<std::size_t>(result.objects->probabilities.cols());
  if (objects_by_class_.size() < classes)
    objects_by_class_.resize(classes, 0);
  for (const int object_class : result.objects->classes)
    ++objects_by_class_[static_cast<std::size_t>(object_class)];
}

LiveStatus
LiveSession::statusLocked() const
{
  LiveStatus status;
  status.received = received_;
  status.processed = processed_;
  status.failed = failed_;
  status.dropped = dropped_;
  status.queued = queue_.size();
  status.views_rendered = views_rendered_;
  status.views_skipped = views_skipped_;
  status.views_failed = views_failed_;
  for (const std::uint64_t count : objects_by_class_)
    status.objects += count;
  status.localized = localized_;
  status.localization_failed = localization_failed_;
  const auto end = ended_ ? end_time_ : std::chrono::steady_clock::now();
  status.elapsed_s = started_ ? std::chrono::duration<double>(end - start_time_).count() : 0.0;
  if (status.elapsed_s > 0.0) {
    status.input_rate_hz = static_cast<double>(received_) / status.elapsed_s;
    status.output_rate_hz = static_cast<double>(processed_) / status.elapsed_s;
  }
  status.rss_kb = ended_ ? rss_end_kb_ : residentKb();
  status.last_times = last_times_;
  status.sensor = grabber_.getStatistics();
  return status;
}

LiveStatus
LiveSession::status() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return statusLocked();
}

LiveReport
LiveSession::report() const
{
  LiveReport report;
  std::lock_guard<std::mutex> lock(mutex_);
  report.status = statusLocked();
  const auto& readers = stageReaders();
  for (std::size_t s = 0; s < readers.size(); ++s)
    report.stages.emplace_back(readers[s].first, summarize(stage_ms_[s]));
  report.rss_start_kb = rss_start_kb_;
  report.rss_end_kb = ended_ ? rss_end_kb_ : residentKb();
  // The kernel's high-water mark lags the page count of statm by a few pages: never below the end.
  report.rss_peak_kb = std::max(peakResidentKb(), report.rss_end_kb);
  report.cpu_seconds = (ended_ ? cpu_end_s_ : cpuSeconds()) - cpu_start_s_;
  if (grabber_.hasError()) {
    try {
      grabber_.rethrowError();
    }
    catch (const Error& error) {
      report.stream_error = error.message();
    }
    catch (const std::exception& error) {
      report.stream_error = error.what();
    }
  }
  report.last_failure = last_failure_;
  report.last_view_error = last_view_error_;
  report.last_localization_failure = last_localization_failure_;
  report.objects_by_class = objects_by_class_;
  return report;
}

} // namespace pcl_terrain
