// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/feature_matrix.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/features/lidar_feature_set.h>
#include <pcl_terrain/filters/invalid_return_filter.h>
#include <pcl_terrain/filters/radius_outlier_filter.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>
#include <pcl_terrain/pipeline/pipeline_config.h>
#include <pcl_terrain/segmentation/ground_plane_tracker.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl_terrain {

/** \brief Wall-clock time of each stage of one frame, milliseconds. */
struct StageTimes {
  double filter_ms{0.0};
  double ground_ms{0.0};
  double grid_ms{0.0};
  double features_ms{0.0};

  /** \brief Sum of the stages. */
  double
  total() const
  {
    return filter_ms + ground_ms + grid_ms + features_ms;
  }
};

/** \brief What LidarGridPipeline made of one frame. */
struct LidarGridFrame {
  /** \brief The input with invalid returns set to NaN (same organization and indices). */
  pcl::PointCloud<pcl::PointXYZI>::Ptr valid;
  /** \brief Indices of the points that survived both filters. */
  pcl::Indices kept;
  std::size_t input_points{0}; ///< points in the input
  std::size_t valid_points{0}; ///< after removing invalid returns
  GroundPlaneEstimate ground;
  TerrainGrid grid;
  LidarCellFeatures features;
  StageTimes times;
};

/** \brief The LiDAR half of a frame (§4.3): invalid returns → radius outlier removal → ground
 * plane tracking → terrain grid → the 11 cell features, wired from one PipelineConfig.
 * \details Stateful: the ground-plane reference carries over from frame to frame, so feed the
 * frames of one drive in order (and call reset() between unrelated clouds).
 * \code
 * pcl_terrain::LidarGridPipeline pipeline(config);
 * const pcl_terrain::LidarGridFrame frame = pipeline.process(cloud);
 * for (std::size_t i = 0; i < frame.features.cells.size(); ++i)
 *   if (frame.grid.isClassifiable(frame.features.cells[i])) { ... frame.features.values.row(i) ... }
 * \endcode
 * \note Not thread-safe: one pipeline per stream.
 * \ingroup pipeline
 */
class LidarGridPipeline {
public:
  /** \brief Constructs the stages. \throws InvalidParameter for an invalid config */
  explicit LidarGridPipeline(const PipelineConfig& config = PipelineConfig());

  /** \brief Runs all stages on one frame (sensor frame, x forward, y left, z up).
   * \details An empty cloud, or one without a valid return, gives an empty grid.
   * \throws InvalidInput when no ground plane can be found and there is no reference plane
   */
  LidarGridFrame
  process(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud);

  /** \brief Makes the pipeline extract the cell features on the intensities of a LiDAR feature set
   * (normalized or raw), so that lidarFeatureMatrix() of that set reuses them instead of extracting
   * the frame a second time; default the raw intensities of Eq. 4.4 (`lidar`).
   * \param[in] set the set of the model the frames are for (TerrainClassifier::lidarFeatureSet())
   */
  void
  setFeatureSet(const LidarFeatureSet& set)
  {
    feature_extractor_.setIntensityNormalization(set.normalized_intensity);
  }

  /** \brief Forgets the tracked ground plane (back to the configured mounting). */
  void
  reset();

  /** \brief The configuration. */
  const PipelineConfig&
  config() const
  {
    return config_;
  }

private:
  PipelineConfig config_;
  InvalidReturnFilter<pcl::PointXYZI> invalid_filter_{true};
  RadiusOutlierFilter<pcl::PointXYZI> outlier_filter_;
  GroundPlaneTracker<pcl::PointXYZI> ground_tracker_;
  TerrainGridBuilder<pcl::PointXYZI> grid_builder_;
  LidarFeatureExtractor<pcl::PointXYZI> feature_extractor_;
};

/** \brief The features of a LiDAR feature set for the non-empty cells of a frame, one row per
 * entry of frame.features.cells, columns lidarFeatureSetColumns(set).
 * \details The 11 columns are frame.features when they were extracted on the set's intensities
 * (LidarGridPipeline::setFeatureSet()), else they are extracted again from frame.valid and
 * frame.grid on the set's intensities; a context set appends
 * LidarContextExtractor's columns (computed on the set's own intensity features).
 * \code
 * const pcl_terrain::FeatureMatrix x = pcl_terrain::lidarFeatureMatrix(frame, {true, true});
 * \endcode
 * \note Thread-safe: the extractors are local.
 * \ingroup pipeline
 */
FeatureMatrix
lidarFeatureMatrix(const LidarGridFrame& frame, const LidarFeatureSet& set);

} // namespace pcl_terrain
