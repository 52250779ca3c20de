// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/mapping/map_evaluation.h>
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>

#include <array>
#include <optional>
#include <vector>

namespace pcl_terrain {

/** \brief What a MappingSession does besides building the map. */
struct MappingSessionParameters {
  /** \brief Score the four methods of Tab. 6.1 on every labelled frame (needs a classifier with a
   * spatial model): this builds a second, temporal map from the cell-wise distributions. */
  bool compare_methods{false};
  /** \brief Collect the labelled points, registered by their poses, as the ground truth of the
   * map's cells (PointLabelTruth): the truth of a sequence without a true terrain raster. */
  bool collect_point_truth{false};
};

/** \brief Per-frame confusions of the four methods of Tab. 6.1, on the same grid cells against
 * the same truth.
 * \details Each classified grid cell of a labelled frame (a cell-wise label and a true class, the
 * majority of its labelled points) counts once per method, with the label that the method gives
 * it at that time: `cellwise` the forest's (fused with the camera where there is one), `spatial`
 * the CRF's y*, `temporal` the class of the map cell under the grid cell's centre in a map fused
 * from the cell-wise distributions (Eq. 6.4–6.6), `spatio_temporal` the same in the map fused from
 * the recomputed distributions of Eq. 6.7. Both maps include the frame itself.
 * \ingroup pipeline
 */
struct MethodConfusions {
  explicit MethodConfusions(int classes) : cellwise(classes), spatial(classes), temporal(classes), spatio_temporal(classes) {}

  /** \brief Counts one frame.
   * \param[in] grid the frame's grid
   * \param[in] map_T_ground its ground frame in the maps' frame
   * \param[in] truth the true class per grid cell (majorityCellLabels()), no_class: unknown
   * \param[in] classification its cell-wise and spatial labels (spatial may be empty: then the cell-wise)
   * \param[in] temporal_map, spatio_temporal_map the two maps after this frame's update
   * \note A cell whose centre falls on a map cell without data (a rounding sliver at a border)
   * is skipped for all four methods.
   * \throws InvalidInput for label lists not one per grid cell */
  void
  add(const TerrainGrid& grid,
      const Eigen::Isometry3d& map_T_ground,
      const std::vector<int>& truth,
      const TerrainClassification& classification,
      const TerrainMap& temporal_map,
      const TerrainMap& spatio_temporal_map);

  /** \brief The four methods as the map report names them, in the rows of perClassRates(). */
  static constexpr std::array<const char*, 4> method_names{"cellwise", "spatial", "temporal", "spatio_temporal"};

  /** \brief True-positive rate of each method (rows, in method_names order) for each true class
   * (columns): the rates whose mean over the classes with samples is the method's
   * classification rate; NaN for a class without samples. */
  Eigen::Matrix<double, 4, Eigen::Dynamic>
  perClassRates() const;

  ConfusionMatrix cellwise;
  ConfusionMatrix spatial;
  ConfusionMatrix temporal;
  ConfusionMatrix spatio_temporal;
  int frames{0}; ///< labelled frames scored
};

/** \brief One mapping run: the SpatioTemporalPipeline fed frame by frame into one map, with
 * per-frame scoring of the four methods of Tab. 6.1 and ground truth from labelled points on
 * request — what `pcl_terrain map`, `localize` and `live` run for each frame.
 * \details process() runs the pipeline on a frame and, when the frame carries point labels in the
 * model's classes, scores it (MethodConfusions) and adds its points to the point truth. A frame
 * that starts another run of the same map (a second drive) calls startRun() first: the ground
 * plane is tracked anew, the maps are kept.
 * \code
 * pcl_terrain::MappingSession session(config, classifier, {true, false});
 * for (const auto& frame : frames) {
 *   if (frame.first_of_a_drive)
 *     session.startRun();
 *   session.process(frame.cloud, frame.map_T_sensor, frame.stamp_s, frame.labels, frame.image, camera);
 * }
 * const double temporal = session.methodConfusions().temporal.classificationRate();
 * \endcode
 * \note Stateful and not thread-safe: frames in order, one session per map.
 * \ingroup pipeline
 */
class MappingSession {
public:
  /** \brief \param[in] objects as SpatioTemporalPipeline: fills the map's object layer (§6.6)
   * \throws InvalidParameter as SpatioTemporalPipeline; InvalidParameter when
   * compare_methods is asked of a classifier without a spatial model */
  MappingSession(const PipelineConfig& config,
                 TerrainClassifier classifier,
                 const MappingSessionParameters& parameters,
                 std::optional<ObjectClassifier> objects = std::nullopt);

  /** \brief Processes one frame (SpatioTemporalPipeline::process()) and scores it.
   * \param[in] labels the true class per point of `cloud` as an index into the model's classes or
   * no_class, or empty for an unlabelled frame (mapped, not scored)
   * \throws InvalidInput as SpatioTemporalPipeline::process(), or for labels neither empty nor
   * one per point; a frame that throws leaves the scores unchanged */
  SpatioTemporalFrame
  process(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
          const Eigen::Isometry3d& map_T_sensor,
          double stamp_s,
          const std::vector<int>& labels,
          const cv::Mat& image = cv::Mat(),
          const CameraModel& camera = CameraModel());

  /** \brief The next frame starts another run (drive) of the same map: the ground plane is
   * tracked anew. */
  void
  startRun();

  /** \brief Whether a frame has been mapped. */
  bool
  hasMap() const
  {
    return pipeline_.hasMap();
  }
  /** \brief The map (spatio-temporal with a spatial model, else temporal). \throws InvalidInput before the first frame */
  TerrainMap&
  map()
  {
    return pipeline_.map();
  }
  const TerrainMap&
  map() const
  {
    return pipeline_.map();
  }
  /** \brief The map fused without Eq. 6.7 (compare_methods only).
   * \throws InvalidInput without compare_methods or before the first frame */
  TerrainMap&
  temporalMap();

  /** \brief The four methods' confusions so far. \throws InvalidInput without compare_methods */
  const MethodConfusions&
  methodConfusions() const;

  /** \brief The truth of the labelled points so far.
   * \throws InvalidInput without collect_point_truth or before the first frame */
  const PointLabelTruth&
  pointTruth() const;

  /** \brief The pipeline (classifier, elevation filter, map parameters). */
  const SpatioTemporalPipeline&
  pipeline() const
  {
    return pipeline_;
  }

private:
  void
  score(const SpatioTemporalFrame& frame, const Eigen::Isometry3d& map_T_sensor, const std::vector<int>& labels);

  MappingSessionParameters parameters_;
  SpatioTemporalPipeline pipeline_;
  std::optional<TerrainMap> temporal_map_;
  std::optional<MethodConfusions> methods_;
  std::optional<PointLabelTruth> point_truth_;
};

} // namespace pcl_terrain
