// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/mapping/cell_projection.h>
#include <pcl_terrain/mapping/elevation_filter.h>
#include <pcl_terrain/mapping/temporal_fusion.h>
#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/objects/object_classifier.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>

#include <optional>

namespace pcl_terrain {

/** \brief Wall-clock time of each stage of one spatio-temporal frame, milliseconds. */
struct SpatioTemporalTimes {
  StageTimes lidar;        ///< filter, ground, grid, features
  double forest_ms{0.0};   ///< LiDAR forest
  double camera_ms{0.0};   ///< image features, camera forest, fusion
  double crf_ms{0.0};      ///< annealing + Eq. 6.7
  double map_ms{0.0};      ///< projection (Eq. 6.1–6.3) + temporal update (Eq. 6.4–6.6), map growth included
  double elevation_ms{0.0}; ///< elevation filter (§6.4)
  double objects_ms{0.0};   ///< with an object stage: detection, object forest and the object layer's update (§6.6)

  /** \brief Sum of the stages. */
  double
  total() const
  {
    return lidar.total() + forest_ms + camera_ms + crf_ms + map_ms + elevation_ms + objects_ms;
  }
};

/** \brief What SpatioTemporalPipeline made of one frame. */
struct SpatioTemporalFrame {
  LidarGridFrame lidar;                 ///< the grid and its features
  TerrainClassification classification; ///< cell-wise, fused and spatial labels of the grid
  MapObservation observation;           ///< what entered the map (cell indices valid until the map grows again)
  Eigen::Isometry3d map_T_ground{Eigen::Isometry3d::Identity()}; ///< the frame's ground frame in the map
  /** \brief With an object stage: the frame's classified objects (boxes in its ground frame). */
  std::optional<ClassifiedObjects> objects;
  SpatioTemporalTimes times;
};

/** \brief Spatio-temporal terrain classification and mapping (Fig. 6.1): filter → ground → grid
 * → features → forest(s) → fusion → CRF with Eq. 6.7 → map update (Eq. 6.1–6.6) → elevation
 * (§6.4), per frame, from one PipelineConfig.
 * \details The map starts at the first frame's sensor position and grows with the drive. The
 * distribution entered into the map is the recomputed one of Eq. 6.7 when the classifier has a
 * spatial model (spatio-temporal classification), else the cell-wise or fused one (temporal
 * classification); the cells taken are those with a cell-wise label (classified, not obstacles).
 * Elevation takes every point of the grid: its map-frame x, y and its height above this frame's
 * ground plane, with the plane's inlier height variance as σ_z². With an object classifier
 * (optional stage, §6.6) the map has an object layer over its classes: each object of the frame
 * (classifyObjects()) updates, by Eq. 6.4–6.6 with its class probabilities, the map cells whose
 * centre lies in its upright box's footprint (TemporalFusion::updateObjects()).
 * \code
 * pcl_terrain::SpatioTemporalPipeline pipeline(config, classifier);
 * for (const auto& frame : frames) {
 *   const auto result = pipeline.process(frame.cloud, frame.world_T_lidar, frame.stamp_s, frame.image, camera);
 *   log(result.times.total());
 * }
 * io::saveTerrainMap(pipeline.map(), ...);
 * \endcode
 * \note Stateful (ground plane, map): one pipeline per drive, frames in order. Not thread-safe.
 * \ingroup pipeline
 */
class SpatioTemporalPipeline {
public:
  /** \brief \param[in] objects optional object stage: its classes become the map's object layer
   * \throws InvalidParameter for an invalid config (e.g. map.min_probability ≥ 1/K) */
  SpatioTemporalPipeline(const PipelineConfig& config,
                         TerrainClassifier classifier,
                         std::optional<ObjectClassifier> objects = std::nullopt);

  /** \brief Processes one frame and updates the map.
   * \param[in] cloud the sensor-frame cloud (organized FX6 frame or any cloud)
   * \param[in] map_T_sensor the sensor's pose in the map frame (odometry or world)
   * \param[in] stamp_s the frame's time, seconds (stored in the updated cells)
   * \param[in] image BGR image of the frame, or empty
   * \param[in] camera the camera model of `image`
   * \throws InvalidInput as LidarGridPipeline::process(), TerrainClassifier::classify(), or
   * when the map would exceed map.max_cells; the map is unchanged by a frame that throws before
   * its map update */
  SpatioTemporalFrame
  process(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
          const Eigen::Isometry3d& map_T_sensor,
          double stamp_s,
          const cv::Mat& image = cv::Mat(),
          const CameraModel& camera = CameraModel());

  /** \brief Whether a frame has been processed (the map exists). */
  bool
  hasMap() const
  {
    return map_.has_value();
  }
  /** \brief The map built so far. \throws InvalidInput before the first frame */
  const TerrainMap&
  map() const;
  /** \brief The map, for shrinkToFit() or the object layer. \throws InvalidInput before the first frame */
  TerrainMap&
  map();
  /** \brief Forgets the map and the ground plane (a new drive). */
  void
  reset();
  /** \brief Forgets the ground plane but keeps the map: the next frame starts another drive
   * through the same map. */
  void
  resetGroundPlane();

  /** \brief The classifier. */
  const TerrainClassifier&
  classifier() const
  {
    return classifier_;
  }
  /** \brief The elevation filter (for its obstacle rule). */
  const ElevationFilter&
  elevation() const
  {
    return elevation_;
  }
  /** \brief How it enters grid cells into the map (map.centre_point). */
  const CellProjector&
  projector() const
  {
    return projector_;
  }
  /** \brief Its temporal update (map.min_probability). */
  const TemporalFusion&
  fusion() const
  {
    return fusion_;
  }
  /** \brief The parameters of the map it builds. */
  const TerrainMapParameters&
  mapParameters() const
  {
    return map_parameters_;
  }

private:
  LidarGridPipeline lidar_;
  TerrainClassifier classifier_;
  TerrainMapParameters map_parameters_;
  CellProjector projector_;
  TemporalFusion fusion_;
  ElevationFilter elevation_;
  std::optional<ObjectClassifier> objects_;
  std::optional<TerrainMap> map_;
};

/** \brief The map-frame x, y and the height above ground of every point of a frame's grid: the
 * input of ElevationFilter::update().
 * \ingroup pipeline
 */
Eigen::Matrix3Xf
gridPointsInMap(const LidarGridFrame& frame, const Eigen::Isometry3d& map_T_sensor);

/** \brief The grid cells that enter the map: those with a cell-wise label (classified, not
 * obstacles), per cell of the grid.
 * \ingroup pipeline
 */
std::vector<bool>
mappedCells(const TerrainClassification& classification);

} // namespace pcl_terrain
