// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/classification/fusion.h>
#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/crf/spatial_model.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <optional>
#include <vector>

namespace pcl_terrain {

/** \brief The camera half of a TerrainClassifier: a forest on image features and how to fuse it. */
struct CameraClassifier {
  RandomForest forest;                            ///< trained on `features` (LBP, LTP or TSURF)
  ImageFeatureParameters features;                ///< what the forest was trained on
  FusionMethod fusion{FusionMethod::weighted_sum}; ///< §4.5
  float k{0.5f};                                  ///< camera weight of the weighted sum
};

/** \brief One frame's cell classification.
 * \details Per grid cell: `probabilities.values` (cell-wise p(y|x), fused when there is a
 * camera) and `probabilities.seen`, `cellwise` (most probable class, no_class where unseen or an
 * obstacle), and with a spatial model `spatial` (y* of the CRF, equal to `cellwise` off the CRF's
 * variables) and `spatial_probabilities` (Eq. 6.7 rows for the variables, else the cell-wise rows).
 * Each step of TerrainClassifier fills its part.
 */
struct TerrainClassification {
  CellProbabilities probabilities;
  std::vector<int> cellwise;
  std::vector<int> spatial;                ///< empty without a spatial model
  FeatureMatrix spatial_probabilities;     ///< empty without a spatial model
  crf::InferenceResult inference;          ///< of the CRF (empty without a spatial model)
  std::vector<CellPatch> patches;          ///< the camera patches of the cells (empty without an image)
  FeatureMatrix patch_colours;             ///< mean RGB of each usable patch, in order, for a mean_rgb CRF (else empty)
  int lidar_cells{0};                      ///< cells the LiDAR forest classified
  int camera_cells{0};                     ///< cells the camera forest classified
  int crf_variables{0};                    ///< variables of the CRF
  double lidar_ms{0.0};                    ///< LiDAR forest
  double camera_ms{0.0};                   ///< image features + camera forest
  double crf_ms{0.0};                      ///< annealing + Eq. 6.7
};

/** \brief Classifies the cells of LidarGridPipeline frames: the LiDAR forest on the classifiable
 * cells (§4.3.4), optionally a camera forest on the cells the camera sees and their fusion (§4.5),
 * optionally the CRF of a spatial model over the classified, non-obstacle cells (§5.3) with the
 * recomputed probabilities of Eq. 6.7.
 * \details classify() runs the three steps; each is callable alone, in this order, on one
 * TerrainClassification: classifyLidar(), addCamera(), refineSpatially().
 * \code
 * pcl_terrain::TerrainClassifier classifier(lidar_forest);
 * classifier.setSpatialModel(spatial);                            // optional
 * const auto frame = pipeline.process(cloud);
 * const auto result = classifier.classify(frame);                 // or classify(frame, image, camera)
 * // step by step:
 * auto steps = classifier.classifyLidar(frame);
 * classifier.addCamera(frame, image, camera, steps);              // when usesImage()
 * classifier.refineSpatially(frame, steps);                       // when hasSpatialModel()
 * \endcode
 * \note Immutable after setup; classify() is const and thread-safe.
 * \ingroup pipeline
 */
class TerrainClassifier {
public:
  /** \brief \throws InvalidInput unless the forest is on one of the LiDAR feature sets
   * (LidarFeatureSet: the 11 features of Eq. 4.4, normalized or with context) with its columns */
  explicit TerrainClassifier(RandomForest lidar);

  /** \brief Adds the camera forest. \throws InvalidInput if its classes differ from the LiDAR
   * forest's, or its features from `camera.features`; InvalidParameter for k outside [0, 1] */
  void
  setCamera(CameraClassifier camera);

  /** \brief Adds the CRF. \throws InvalidParameter as SpatialModel::validate() */
  void
  setSpatialModel(const crf::SpatialModel& model);

  /** \brief Classifies one frame; `image` (BGR, of the calibration's size) is used only with a
   * camera forest, and may be empty (a frame without image).
   * A mean_rgb spatial model takes the cells with a usable camera patch as its variables, so a
   * frame without image keeps its cell-wise labels.
   * \throws InvalidInput if the image's size or type differs from the calibration's */
  TerrainClassification
  classify(const LidarGridFrame& frame, const cv::Mat& image = cv::Mat(), const CameraModel& camera = CameraModel()) const;

  /** \brief The LiDAR step: the forest on the classifiable cells; fills `probabilities`,
   * `cellwise`, `lidar_cells` and `lidar_ms`. */
  TerrainClassification
  classifyLidar(const LidarGridFrame& frame) const;

  /** \brief The camera step on a LiDAR result: image features of the cells' patches, the camera
   * forest and the fusion (§4.5), and the patches' mean colours for a mean_rgb CRF; fills
   * `patches`, `patch_colours`, `camera_cells`, `camera_ms`, fuses `probabilities` and updates
   * `cellwise`. An empty image (a frame without one) leaves the result unchanged.
   * \throws InvalidInput when nothing uses the image (see usesImage()), for a result of another
   * grid, or if the image's size or type differs from the calibration's */
  void
  addCamera(const LidarGridFrame& frame, const cv::Mat& image, const CameraModel& camera, TerrainClassification& result) const;

  /** \brief The spatial step on a cell-wise (or fused) result: the CRF over the classified,
   * non-obstacle cells and Eq. 6.7; fills `spatial`, `spatial_probabilities`, `inference`,
   * `crf_variables` and `crf_ms`.
   * \throws InvalidInput without a spatial model, or for a result of another grid */
  void
  refineSpatially(const LidarGridFrame& frame, TerrainClassification& result) const;

  /** \brief Whether addCamera() has work: a camera forest, or a spatial model on mean colours. */
  bool
  usesImage() const;

  /** \brief Whether a spatial model is set (refineSpatially() runs). */
  bool
  hasSpatialModel() const
  {
    return spatial_.has_value();
  }

  /** \brief The LiDAR forest. */
  const RandomForest&
  lidarForest() const
  {
    return lidar_;
  }

  /** \brief The LiDAR feature set of the forest; give it to LidarGridPipeline::setFeatureSet() so
   * that classifyLidar() uses the frame's features as they are. */
  const LidarFeatureSet&
  lidarFeatureSet() const
  {
    return lidar_set_;
  }

private:
  RandomForest lidar_;
  LidarFeatureSet lidar_set_; // of lidar_, whose features classifyLidar() computes
  std::optional<CameraClassifier> camera_;
  std::optional<crf::SpatialModel> spatial_;
};

} // namespace pcl_terrain
