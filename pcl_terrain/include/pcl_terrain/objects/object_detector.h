// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/objects/above_ground_filter.h>
#include <pcl_terrain/objects/euclidean_clusterer.h>
#include <pcl_terrain/objects/object_features.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <limits>
#include <string>

namespace pcl_terrain {

/** \brief Parameters of ObjectDetector; defaults are the dissertation's where it gives them.
 * \ingroup objects
 */
struct ObjectDetectorParameters {
  float min_height_m{0.15f};       ///< points above this ground height are clustered (the grid's obstacle height, §4.3)
  double cluster_tolerance_m{0.2}; ///< Euclidean cluster tolerance r (§6.7)
  int min_cluster_size{5};         ///< smaller clusters are dropped (see EuclideanClusterer)
  int max_cluster_size{std::numeric_limits<int>::max()}; ///< larger clusters are dropped
  int histogram_bins{default_object_histogram_bins};     ///< B of Eq. 6.11 (14, Tab. 6.3)
  float intensity_low{0.0f};       ///< the histogram's intensity range
  float intensity_high{1.0f};      ///< (see ObjectFeatureExtractor::setIntensityRange())

  /** \brief Throws InvalidParameter naming the first invalid field (prefix + name). */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief The objects of one frame. */
struct DetectedObjects {
  pcl::Indices candidates;                 ///< the points above the ground that were clustered
  std::vector<pcl::PointIndices> clusters; ///< one per object (EuclideanClusterer's order)
  ObjectFeatures features;                 ///< boxes and Eq. 6.11 features, one per cluster
};

/** \brief Detects the objects of a frame (§6.6): the points above the ground plane, their
 * Euclidean clusters, each cluster's upright box and feature vector, ready for an object forest.
 * \code
 * pcl_terrain::ObjectDetector detector;                      // the defaults of §6.6
 * const auto frame = lidar_pipeline.process(cloud);          // filters and ground plane
 * const pcl_terrain::DetectedObjects objects =
 *     detector.detect(frame.valid, frame.kept, frame.ground.ground_T_sensor);
 * const auto p = object_forest.probabilities(objects.features.values);
 * \endcode
 * \note Not thread-safe (it keeps the stages' scratch space): one detector per stream.
 * \ingroup objects
 */
class ObjectDetector {
public:
  /** \brief Configures the stages. \throws InvalidParameter for invalid parameters */
  explicit ObjectDetector(const ObjectDetectorParameters& parameters = ObjectDetectorParameters());

  /** \brief Detects the objects among the points `indices` of `cloud`.
   * \param[in] cloud the frame (sensor frame; NaN points are skipped)
   * \param[in] indices the points to consider (e.g. the outlier filter's inliers)
   * \param[in] ground_T_sensor the frame's sensor → ground transform
   * \return candidates, clusters and features; all empty when nothing stands above the ground
   */
  DetectedObjects
  detect(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
         const pcl::Indices& indices,
         const Eigen::Isometry3f& ground_T_sensor);

  /** \brief The parameters. */
  const ObjectDetectorParameters&
  parameters() const
  {
    return parameters_;
  }

private:
  ObjectDetectorParameters parameters_;
  AboveGroundFilter<pcl::PointXYZI> above_ground_;
  EuclideanClusterer<pcl::PointXYZI> clusterer_;
  ObjectFeatureExtractor<pcl::PointXYZI> features_;
};

} // namespace pcl_terrain
