// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/source.h>
#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/pipeline/localization_run.h>
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>
#include <pcl_terrain/simulation/camera_renderer.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace pcl_terrain {

/** \brief One frame as it enters the live pipeline: the grabber's cloud with its pose and image. */
struct LiveFrame {
  pcl::PointCloud<pcl::PointXYZI>::ConstPtr cloud; ///< organized FX6 frame, laser3d
  Eigen::Isometry3d map_T_sensor{Eigen::Isometry3d::Identity()}; ///< odometry (or true) pose of laser3d
  double stamp_s{0.0};                              ///< host time, seconds
  cv::Mat image;                                    ///< BGR camera image of the frame, or empty
  std::uint64_t sequence{0};                        ///< 0-based number of the frame in the stream
  std::optional<Pose2d> odometry;                   ///< robot (x, y, yaw) by odometry, where the source has it
  std::optional<Pose2d> true_pose;                  ///< robot (x, y, yaw) in the world, where known (a simulator)
};

/** \brief Turns a cloud from the grabber into a LiveFrame (pose from odometry or a simulator,
 * image from the camera). Runs on the grabber's thread. */
using LiveFrameAnnotator = std::function<LiveFrame(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr&)>;

/** \brief The annotator without odometry or camera: identity pose, header stamp, no image
 * (a sensor standing still maps in its own frame). */
LiveFrameAnnotator
staticSensorAnnotator();

/** \brief The camera of the simulated robot: simulation::DriveSimulationParameters::defaultCamera()
 * (640 × 480) with camera_T_lidar of simulation::SensorRig, as `pcl_terrain simulate` uses. */
CameraModel
simulatedCamera();

/** \brief The annotator of a `sim:WORLD.yaml` source: frame n (header.seq) at the simulator's
 * own pose world_T_lidar(n), so the map is in the world frame, with the robot's true pose and
 * its drifting odometry (SimulatedWorld::robot) where the world has a trajectory.
 * \details Without a trajectory the sensor stands at SimulatedTransport::defaultPose(). Images
 * come from simulatedCameraImages(), off the grabber's thread. */
LiveFrameAnnotator
simulatedWorldAnnotator(const fx6::SimulatedWorld& world);

/** \brief The image of a frame, taken on the pipeline worker just before the frame is processed
 * (a camera's image of that moment, or a simulator's rendering); an empty Mat: the frame has none. */
using LiveImageSource = std::function<cv::Mat(const LiveFrame&)>;

/** \brief The simulated camera of a `sim:WORLD.yaml` source at its own rate: for every
 * `image_every`-th frame (sequence % image_every == 0) the image of simulation::CameraRenderer
 * from the camera's pose (map_T_sensor · camera_T_lidar⁻¹), none for the others — as
 * `pcl_terrain simulate --image-every` and the drives of data set II, whose camera runs slower
 * than the LiDAR.
 * \details It runs on the pipeline worker, not on the grabber's thread: a camera renders in its
 * own time, and the sensor's 16 Hz must not wait for it (rendered on the grabber's thread, one
 * 640 × 480 image per frame held the simulated FX6 to 8–9 Hz on one core, docs/performance.md).
 * \param[in] camera e.g. simulatedCamera()
 * \param[in] image_every >= 1
 * \throws InvalidParameter for image_every = 0 or an invalid camera model */
LiveImageSource
simulatedCameraImages(const fx6::SimulatedWorld& world,
                      const CameraModel& camera,
                      unsigned image_every,
                      simulation::Lighting lighting = simulation::Lighting::midday);

/** \brief Median, 99th percentile and mean of a stage's per-frame times, milliseconds. */
struct StageSummary {
  double median_ms{0.0};
  double p99_ms{0.0};
  double mean_ms{0.0};
};

/** \brief Counters of a live run; received = processed + failed + dropped + queued. */
struct LiveStatus {
  std::uint64_t received{0};  ///< frames the grabber delivered
  std::uint64_t processed{0}; ///< frames the pipeline processed into the map
  std::uint64_t failed{0};    ///< frames whose processing threw (InvalidInput for a bad frame); the map survives them
  std::uint64_t dropped{0};   ///< frames dropped because the queue was full (the pipeline fell behind)
  std::uint64_t queued{0};    ///< frames waiting in the queue now
  std::uint64_t views_rendered{0}; ///< views the view callback finished
  std::uint64_t views_skipped{0};  ///< views not rendered because the renderer was still busy
  std::uint64_t views_failed{0};   ///< views whose callback threw
  std::uint64_t objects{0};        ///< objects the pipeline's object stage found, over all processed frames
  std::uint64_t localized{0};      ///< processed frames the localization run took
  std::uint64_t localization_failed{0}; ///< processed frames it rejected (mapped all the same)
  double elapsed_s{0.0};      ///< since start()
  double input_rate_hz{0.0};  ///< received / elapsed
  double output_rate_hz{0.0}; ///< processed / elapsed
  std::uint64_t rss_kb{0};    ///< resident memory of the process now, KiB
  SpatioTemporalTimes last_times; ///< stage times of the last processed frame
  Fx6Grabber::Statistics sensor;  ///< the grabber's counters: corrupt messages, sensor-side drops
};

/** \brief What a live run did: the final counters, per-stage times, memory and the error that
 * ended it, if any. */
struct LiveReport {
  LiveStatus status;
  /** \brief Per stage (filter, ground, grid, features, forest, camera, crf, map, elevation, objects, total). */
  std::vector<std::pair<std::string, StageSummary>> stages;
  std::uint64_t rss_start_kb{0}; ///< resident memory at start(), KiB
  std::uint64_t rss_end_kb{0};   ///< at the end of stop(), KiB
  std::uint64_t rss_peak_kb{0};  ///< peak resident memory of the process, KiB
  double cpu_seconds{0.0};       ///< user + system CPU time of the process from start() to the end of stop()
  std::string stream_error;      ///< why the stream ended (device lost, damaged recording), empty if stopped
  std::string last_failure;      ///< message of the last frame the pipeline rejected
  std::string last_view_error;   ///< message of the last view that failed
  std::string last_localization_failure; ///< message of the last frame the localization run rejected
  /** \brief Objects found per object class (index of the object model's classes); empty without an object stage. */
  std::vector<std::uint64_t> objects_by_class;
};

/** \brief Parameters of a LiveSession. */
struct LiveSessionParameters {
  /** \brief Frames the queue between grabber and pipeline holds; when full, the oldest is dropped. */
  std::size_t queue_capacity{8};
  /** \brief Hand every N-th processed frame to `view` (0: none). */
  unsigned view_every{0};
  /** \brief Pose (and image, if the sensor delivers one with it) of each frame, on the grabber's
   * thread; default staticSensorAnnotator(). */
  LiveFrameAnnotator annotate;
  /** \brief The image of a frame without one, on the pipeline worker; empty: none. */
  LiveImageSource images;
  /** \brief The camera model of the frames' images (intrinsics, camera_T_lidar). */
  CameraModel camera;
  /** \brief The LiDAR's mounting on the robot, for the localization's observation. */
  Eigen::Isometry3d robot_T_lidar{Eigen::Isometry3d::Identity()};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief What the view callback gets: a processed frame and a snapshot of the map after it. */
struct LiveView {
  LiveFrame input;
  SpatioTemporalFrame result;
  std::shared_ptr<const TerrainMap> map; ///< a copy: the worker goes on updating its own
  LiveStatus status;                     ///< the counters when the frame was done
  /** \brief With a localization run: its record of the frame (empty if it rejected the frame). */
  std::optional<LocalizationFrameRecord> localization;
  /** \brief With a localization run: a copy of its particles after the frame, map frame. */
  Particles particles;
};

/** \brief The live loop of DESIGN.md, "Live": Fx6Grabber → bounded queue → one pipeline worker
 * (SpatioTemporalPipeline: classification, map, elevation, objects; optionally Monte Carlo
 * localization on a prior map) → a view thread on every N-th result.
 * \details The grabber's callback annotates each cloud (pose, image) and queues it; when the
 * queue is full the oldest frame is dropped and counted, so the map follows the newest frames and
 * received = processed + failed + dropped once stop() has emptied the queue. The worker runs the
 * pipeline; a frame whose processing throws (InvalidInput for a bad frame) is counted as failed and
 * the map survives it. With a LocalizationRun the worker hands it each processed frame with the
 * pipeline's grid and labels (LocalizationRun::process(frame, lidar, classification): classified
 * once) and the frame's odometry and true pose; a frame it rejects is counted
 * (localization_failed) and stays in the map. Every
 * view_every-th processed frame is copied with a snapshot of the map into a one-slot mailbox that
 * a thread of its own hands to the view callback (e.g. an off-screen renderer writing PNGs); when
 * the view thread is still busy the view is skipped and counted, never waited for. When the
 * stream ends by itself (device lost, end or damage of a recording) streaming() turns false and
 * the report carries the grabber's error; stop() then still processes what is queued.
 * \code
 * pcl_terrain::Fx6Grabber grabber(pcl_terrain::fx6::makeTransport("sim"));
 * pcl_terrain::SpatioTemporalPipeline pipeline(config, classifier);
 * pcl_terrain::LiveSession session(grabber, pipeline, parameters, [](const pcl_terrain::LiveView& view) { render(view); });
 * session.start();
 * while (session.streaming() && !interrupted) { print(session.status()); sleep(1 s); }
 * session.stop();                       // the queue is processed, threads joined
 * io::saveTerrainMapAtomically(pipeline.map(), "out/map");
 * const pcl_terrain::LiveReport report = session.report();
 * \endcode
 * \note The grabber and the pipeline must outlive the session and are not touched by others
 * between start() and stop(); after stop() the pipeline's map is the caller's again. status()
 * and report() may be called from any thread. The view callback runs on the view thread only
 * (one thread for the whole run, as VTK requires) and is destroyed there when the session stops,
 * so that a renderer it owns is created and freed on the same thread.
 * \ingroup grabber
 */
class LiveSession {
public:
  /** \brief Called on the view thread with every view_every-th processed frame. */
  using ViewCallback = std::function<void(const LiveView&)>;

  /** \brief Wires nothing yet.
   * \param[in] localization optional: localizes every processed frame (it must outlive the
   * session, and is the caller's again after stop())
   * \throws InvalidParameter as LiveSessionParameters::validate(), or for view_every > 0 without a callback */
  LiveSession(Fx6Grabber& grabber,
              SpatioTemporalPipeline& pipeline,
              LiveSessionParameters parameters,
              ViewCallback view = ViewCallback(),
              LocalizationRun* localization = nullptr);
  /** \brief stop(); never throws. */
  ~LiveSession() noexcept;
  LiveSession(const LiveSession&) = delete;
  LiveSession&
  operator=(const LiveSession&) = delete;

  /** \brief Starts the worker and view threads and the grabber.
   * \throws InvalidInput if already started; what Fx6Grabber::start() throws (the threads are
   * then stopped again) */
  void
  start();

  /** \brief Stops the grabber, processes what is queued, lets the view thread finish its view and
   * joins both threads. Safe to call repeatedly. */
  void
  stop();

  /** \brief Whether the grabber is still delivering (false after stop(), device loss or the end of a recording). */
  bool
  streaming() const;

  /** \brief The counters now. */
  LiveStatus
  status() const;

  /** \brief The counters, per-stage times and memory; complete after stop(). */
  LiveReport
  report() const;

private:
  void
  enqueue(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud);
  void
  work();
  void
  renderViews();
  void
  record(const SpatioTemporalFrame& result);
  /** Localizes a processed frame; empty when the run rejects it (counted). */
  std::optional<LocalizationFrameRecord>
  localize(const LiveFrame& frame, const SpatioTemporalFrame& result);
  LiveStatus
  statusLocked() const;

  Fx6Grabber& grabber_;
  SpatioTemporalPipeline& pipeline_;
  LiveSessionParameters parameters_;
  ViewCallback view_;
  LocalizationRun* localization_;

  mutable std::mutex mutex_;
  std::condition_variable queue_changed_;
  std::condition_variable mailbox_changed_;
  std::deque<LiveFrame> queue_;
  std::optional<LiveView> mailbox_;
  bool started_{false};
  bool stopping_{false};
  bool view_busy_{false};
  bool worker_done_{false};
  std::uint64_t received_{0};
  std::uint64_t processed_{0};
  std::uint64_t failed_{0};
  std::uint64_t dropped_{0};
  std::uint64_t views_rendered_{0};
  std::uint64_t views_skipped_{0};
  std::uint64_t views_failed_{0};
  std::uint64_t localized_{0};
  std::uint64_t localization_failed_{0};
  std::vector<std::uint64_t> objects_by_class_;
  SpatioTemporalTimes last_times_;
  std::vector<std::vector<float>> stage_ms_; ///< per stage, one entry per processed frame
  std::string last_failure_;
  std::string last_view_error_;
  std::string last_localization_failure_;
  std::uint64_t rss_start_kb_{0};
  std::uint64_t rss_end_kb_{0};
  double cpu_start_s_{0.0};
  double cpu_end_s_{0.0};
  std::chrono::steady_clock::time_point start_time_;
  std::chrono::steady_clock::time_point end_time_;
  bool ended_{false};

  boost::signals2::connection cloud_connection_;
  std::thread worker_;
  std::thread viewer_;
};

} // namespace pcl_terrain
