// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/localization/monte_carlo_localization.h>
#include <pcl_terrain/localization/terrain_segments.h>
#include <pcl_terrain/objects/object_classifier.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>

#include <Eigen/Geometry>

#include <chrono>
#include <optional>
#include <vector>

namespace pcl_terrain {

/** \brief How a LocalizationRun starts, what it does to the belief, and how it is scored. */
struct LocalizationRunParameters {
  /** \brief The particle filter (2000 particles, κ = 0.5, §6.7). */
  MonteCarloLocalizationParameters filter;
  /** \brief Start around this pose (map frame); without it around the first frame's true pose
   * taken into the map frame, or globally when `global` is set. */
  std::optional<Pose2d> initial_pose;
  /** \brief Global localization: particles uniform over the map's known cells (§2.5). */
  bool global{false};
  /** \brief At this frame the belief is carried away (kidnapped robot, §2.5); -1: never. Frames
   * count the ones process() recorded, so a skipped frame shifts it by one. */
  int kidnap_at{-1};
  /** \brief How far back along the estimated track the belief is carried, metres of driving
   * (20 m, ours: beyond any segment of the campus loop's 9 but a fraction of its 120 m). */
  double kidnap_distance_m{20.0};
  /** \brief The error below which the filter counts as converged or recovered once it stays there
   * to the end, metres (1 m, issue 13). */
  double converged_error_m{1.0};
  /** \brief An estimate counts as in the true terrain segment when a cell of that segment lies
   * within this distance of it, metres (0.5 m, ours: the §6.7 criterion allows no frame outside,
   * and a border crossed a frame early is not a lost robot). */
  double segment_tolerance_m{0.5};
  /** \brief The map frame in the world: a map lives in its drive's odometry frame, which the
   * simulator and the drive format put on the world frame at that drive's first frame
   * (map_T_world = odometry₀ ∘ (world_T_robot₀)⁻¹ = identity; localizationMapInWorld()). */
  Eigen::Isometry2d map_T_world{Eigen::Isometry2d::Identity()};
  /** \brief The localized drive's odometry frame in the world, likewise (identity for drives). */
  Eigen::Isometry2d world_T_odometry{Eigen::Isometry2d::Identity()};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief One frame of the localized drive. */
struct LocalizationFrameInput {
  pcl::PointCloud<pcl::PointXYZI>::ConstPtr cloud; ///< sensor frame (laser3d)
  cv::Mat image;                                   ///< BGR, or empty
  CameraModel camera;                              ///< of `image`
  Pose2d odometry{Pose2d::Zero()};                 ///< robot (x, y, yaw), the drive's odometry frame
  std::optional<Pose2d> true_pose;                 ///< robot (x, y, yaw) in the world, where known
  Eigen::Isometry3d robot_T_lidar{Eigen::Isometry3d::Identity()}; ///< the LiDAR's mounting
};

/** \brief What one frame gave: the estimate and, where the truth is known, its score. Positions
 * of the score are in the world frame. */
struct LocalizationFrameRecord {
  int frame{0};                       ///< index in the run
  LocalizationResult result;          ///< estimate and filter state, map frame
  Pose2d estimate_in_world{Pose2d::Zero()};
  Pose2d odometry_in_world{Pose2d::Zero()};
  std::optional<Pose2d> true_pose;    ///< world frame
  double distance_m{0.0};             ///< driven since the first frame (true path, else odometry)
  double error_m{-1.0};               ///< |estimate − truth| in x, y; -1 without truth
  double odometry_error_m{-1.0};      ///< |odometry − truth|; -1 without truth
  int true_segment{-1};               ///< TerrainSegments of the true terrain; -1: none
  int estimated_segment{-1};          ///< segment under the estimate
  int odometry_segment{-1};           ///< segment under the odometry
  bool in_true_segment{false};        ///< the estimate within segment_tolerance_m of the true segment
  bool odometry_in_true_segment{false};
  bool kidnapped{false};              ///< the belief was carried away before this frame's update
  int labelled_cells{0};              ///< |I_t| of the observation
  int occupied_cells{0};              ///< |I_h|
  int objects{0};                     ///< objects found in the frame (with an object classifier)
  int object_cells{0};                ///< grid cells under them: the object cells of w_o
};

/** \brief The figures of one estimator (the filter, or odometry alone) over a run (§6.7). */
struct LocalizationScore {
  /** \brief §6.7: from the first to the last frame the estimate is always in the true terrain
   * segment (within segment_tolerance_m); false without scored frames. */
  bool success{false};
  double segment_accuracy{0.0};        ///< fraction of the scored frames in the true segment
  double mean_position_error_m{0.0};
  double final_position_error_m{0.0};
  double max_position_error_m{0.0};
  /** \brief With a global start: distance driven until the error stays below converged_error_m
   * to the end; empty if it never does (or not a global start). */
  std::optional<double> converged_after_m;
  /** \brief With a kidnapping: distance driven after it until the error stays below
   * converged_error_m to the end; empty if it never does (or no kidnapping). */
  std::optional<double> recovered_after_m;
};

/** \brief The summary of a run: the filter beside odometry alone. */
struct LocalizationSummary {
  int frames{0};               ///< frames processed
  int scored_frames{0};        ///< frames with a true pose in a true terrain segment
  double distance_m{0.0};      ///< driven over the run
  int objects{0};              ///< objects found over the run (with an object classifier)
  int object_cells{0};         ///< object cells observed over the run
  int frames_with_object_cells{0}; ///< frames whose observation had object cells
  LocalizationScore filter;    ///< the particle filter's estimate
  LocalizationScore odometry;  ///< odometry alone (no belief: never converges or recovers)
  double mean_frame_ms{0.0};   ///< classification + observation + filter, per frame
  double mean_filter_ms{0.0};  ///< MonteCarloLocalization::update() alone, per frame
};

/** \brief Semantic localization of one drive on a prior map, frame by frame, scored against the
 * truth (§6.5, §6.7).
 * \details Per frame: the LiDAR half of the pipeline (filter, ground, grid, features), the
 * terrain classifier's steps (forest, camera fusion, CRF with Eq. 6.7 when the classifier has
 * them), the observation of the labelled and occupied cells (makeLocalizationObservation(), the
 * spatial labels where the CRF gave them), the motion update from the frame's odometry, the
 * sensor update and the estimate (MonteCarloLocalization). With an object classifier the frame's
 * objects (classifyObjects(): clusters above the ground, classified by the object forest) label
 * the grid cells under their footprints (objectLabelsOfCells()), which the filter weighs against
 * the map's object layer (w_o, §6.6, ParticleWeighting). Where the frame carries its true pose
 * the estimate and the odometry alone are taken into the world frame and scored: position error
 * and the terrain segment of the true terrain map (TerrainSegments) at the truth, the estimate
 * and the odometry.
 *
 * Frames: the map lives in the mapping drive's odometry frame and the localized drive's odometry
 * in its own; LocalizationRunParameters::map_T_world and world_T_odometry relate both to the
 * world (localizationMapInWorld()). Without initial_pose the filter starts around the first
 * frame's true pose taken into the map frame, map_T_world ∘ world_T_robot₀.
 * \code
 * pcl_terrain::LocalizationRun run(config, classifier, map, true_terrain_map, parameters);
 * for (each frame)
 *   const pcl_terrain::LocalizationFrameRecord record = run.process(frame);
 * const pcl_terrain::LocalizationSummary summary = run.summary();
 * \endcode
 * \note Stateful: the frames of one drive in order. Not thread-safe.
 * \ingroup pipeline
 */
class LocalizationRun {
public:
  /** \brief A run on `map` for `classifier`'s classes.
   * \param[in] config the pipeline parameters (ground, grid; as the map was built with); its
   * `elevation.obstacle_height` is the τ of the filter's height weight (Eq. 6.9), as of the map's
   * obstacle layer, in place of parameters.filter.weighting.obstacle_height
   * \param[in] classifier the terrain classifier; its classes must be the map's
   * \param[in] map the prior map, map frame
   * \param[in] true_terrain the true terrain in the world frame (its segments score the run), or
   * an empty optional for a drive without truth
   * \param[in] parameters start, kidnapping and scoring
   * \param[in] objects the object classifier whose objects enter the observation, its classes
   * those of the map's object layer; empty: terrain and elevation only
   * \throws InvalidParameter as LocalizationRunParameters::validate() or PipelineConfig
   * \throws InvalidInput as MonteCarloLocalization (a map of other classes or object classes, a
   * map without an object layer for an object classifier, an empty map, an initial pose off the
   * map) or for a true terrain map of other classes than the classifier's */
  LocalizationRun(const PipelineConfig& config,
                  TerrainClassifier classifier,
                  const TerrainMap& map,
                  const std::optional<TerrainMap>& true_terrain,
                  const LocalizationRunParameters& parameters = LocalizationRunParameters(),
                  std::optional<ObjectClassifier> objects = std::nullopt);

  /** \brief Localizes one frame.
   * \throws InvalidInput for the first frame without initial_pose, global or true pose (or a
   * true pose off the map), a non-finite or jumping odometry (the filter is then unchanged), or
   * as LidarGridPipeline::process() and TerrainClassifier::classify(); a frame that throws is not
   * recorded
   * \throws InvalidParameter at kidnap_at when the run has driven less than kidnap_distance_m */
  LocalizationFrameRecord
  process(const LocalizationFrameInput& frame);

  /** \brief Localizes one frame that the caller has already run through the LiDAR pipeline and
   * the classifier, e.g. SpatioTemporalPipeline::process() in `pcl_terrain live`, so that a frame
   * that is mapped and localized is classified once; frame.cloud and frame.image are not read.
   * \param[in] lidar the frame's grid (LidarGridPipeline::process() with this run's config)
   * \param[in] classification its labels (TerrainClassifier::classify() with this run's classifier)
   * \throws as process(frame), except the LiDAR pipeline's and the classifier's errors */
  LocalizationFrameRecord
  process(const LocalizationFrameInput& frame, const LidarGridFrame& lidar, const TerrainClassification& classification);

  /** \brief The figures over the frames processed so far. */
  LocalizationSummary
  summary() const;

  /** \brief The records of the frames processed so far. */
  const std::vector<LocalizationFrameRecord>&
  records() const
  {
    return records_;
  }

  /** \brief The filter (its particles, map frame). */
  const MonteCarloLocalization&
  filter() const
  {
    return filter_;
  }

private:
  /** Localizes a classified frame; `start` is when its processing began (for mean_frame_ms). */
  LocalizationFrameRecord
  localize(const LocalizationFrameInput& frame,
           const LidarGridFrame& lidar,
           const TerrainClassification& classification,
           std::chrono::steady_clock::time_point start);

  /** Scores `record` against its truth. */
  void
  score(LocalizationFrameRecord& record) const;

  /** The belief carried back kidnap_distance_m along the estimated track. \throws
   * InvalidParameter when the run has not driven that far yet */
  void
  kidnap();

  LocalizationRunParameters parameters_;
  LidarGridPipeline lidar_;
  TerrainClassifier classifier_;
  std::optional<ObjectClassifier> objects_;
  MonteCarloLocalization filter_;
  std::optional<TerrainSegments> segments_;
  std::vector<LocalizationFrameRecord> records_;
  double total_ms_{0.0};
  double filter_ms_{0.0};
};

/** \brief The map frame in the world from the mapping drive's first frame: its odometry pose
 * (x, y, yaw, the map frame) and its true robot pose in the world (x, y, yaw):
 * map_T_world = odometry₀ ∘ (world_T_robot₀)⁻¹. Also world_T_odometry of a localized drive,
 * inverted. \ingroup pipeline */
Eigen::Isometry2d
localizationMapInWorld(const Pose2d& first_odometry, const Pose2d& first_true_pose);

/** \brief A planar pose as a 2-D rigid transform. \ingroup pipeline */
Eigen::Isometry2d
isometryOfPose(const Pose2d& pose);

/** \brief A 2-D rigid transform as a planar pose (x, y, yaw). \ingroup pipeline */
Pose2d
poseOfIsometry(const Eigen::Isometry2d& transform);

/** \brief The planar robot pose (x, y, yaw about z) of a 3-D pose. \ingroup pipeline */
Pose2d
planarPose(const Eigen::Isometry3d& pose);

} // namespace pcl_terrain
