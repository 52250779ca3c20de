// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/objects/upright_box.h>

#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Intensity-histogram bins B of the object features by default: 14, the best of the
 * dissertation's sweep B = 2…30 for the forest of 100 trees (Tab. 6.3). */
inline constexpr int default_object_histogram_bins = 14;

/** \brief The object classes of the dissertation's experiments (§6.7, Fig. 6.8), in model order. */
inline const std::vector<std::string>&
objectClassNames()
{
  static const std::vector<std::string> names{"bench", "birch", "boxwood", "car", "roses", "stone"};
  return names;
}

/** \brief Feature-set name of the object features with B histogram bins (`object b=14`), so that
 * an object model is only applied to the features it was trained on. */
std::string
objectFeatureSet(int bins);

/** \brief Column names of the 10 + B object features of Eq. 6.11: `length`, `width`, `height`,
 * `density`, `i_min`, `i_max`, `i_range`, `i_mean`, `i_median`, `i_sigma`, `h_1` … `h_B`.
 * \throws InvalidParameter unless bins >= 1 */
std::vector<std::string>
objectFeatureNames(int bins);

/** \brief The schema of an object forest over these features and classes (default: the six of
 * §6.7), for RandomForest::train(). */
ModelSchema
objectModelSchema(int bins, const std::vector<std::string>& class_names = objectClassNames());

/** \brief The objects of one frame: their boxes and feature vectors. */
struct ObjectFeatures {
  std::vector<UprightBox> boxes; ///< one per cluster, ground frame
  FeatureMatrix values;          ///< one row per cluster, columns as objectFeatureNames()
};

/** \brief Computes the feature vector x_object of Eq. 6.11 (length 10 + B) of every cluster
 * (§6.6), with its upright box.
 * \details Geometric features: the box's length, width (principal axes of the x–y projection)
 * and height (the highest point above the ground), and the density ρ = N / (length · width ·
 * height). A flat or one-point cluster has a box of zero volume, so each dimension enters ρ at
 * least as the minimum extent (default 0.01 m): ρ stays finite and ranks such clusters as dense.
 * Intensity features: I_min, I_max, I_r, I_μ, I_m, I_σ as for terrain cells
 * (features/intensity_statistics.h), and a histogram of B bins over the intensity range
 * [low, high] (default [0, 1]), each bin the fraction of the cluster's points in it (so the
 * histogram does not grow with N), values outside the range counted in the end bins.
 * \code
 * pcl_terrain::ObjectFeatureExtractor<pcl::PointXYZI> extractor;
 * extractor.setInputCloud(valid);
 * extractor.setGroundTransform(ground.ground_T_sensor);
 * pcl_terrain::ObjectFeatures objects;
 * extractor.compute(clusters, objects);   // clusters of EuclideanClusterer
 * const auto p = forest.probabilities(objects.values);
 * \endcode
 * \ingroup objects
 */
template <typename PointT>
class ObjectFeatureExtractor : public pcl::PCLBase<PointT> {
public:
  using Ptr = pcl::shared_ptr<ObjectFeatureExtractor<PointT>>;
  using ConstPtr = pcl::shared_ptr<const ObjectFeatureExtractor<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** \brief Sets the sensor→ground transform (default identity). */
  void
  setGroundTransform(const Eigen::Isometry3f& ground_T_sensor)
  {
    ground_T_sensor_ = ground_T_sensor;
  }
  /** \brief See setGroundTransform(). */
  const Eigen::Isometry3f&
  getGroundTransform() const
  {
    return ground_T_sensor_;
  }

  /** \brief Sets the number B of histogram bins (default 14, Tab. 6.3).
   * \throws InvalidParameter unless B >= 1 */
  void
  setHistogramBins(int bins);
  /** \brief See setHistogramBins(). */
  int
  getHistogramBins() const
  {
    return bins_;
  }

  /** \brief Sets the intensity range the histogram spans (default [0, 1]).
   * \throws InvalidParameter unless both are finite and low < high */
  void
  setIntensityRange(float low, float high);
  /** \brief See setIntensityRange(). */
  float
  getIntensityLow() const
  {
    return intensity_low_;
  }
  /** \brief See setIntensityRange(). */
  float
  getIntensityHigh() const
  {
    return intensity_high_;
  }

  /** \brief Sets the smallest extent a box dimension counts with in the density, metres
   * (default 0.01). \throws InvalidParameter unless > 0 */
  void
  setMinExtent(float extent_m);
  /** \brief See setMinExtent(). */
  float
  getMinExtent() const
  {
    return min_extent_;
  }

  /** \brief Computes boxes and features of the clusters.
   * \param[in] clusters point indices into the input cloud, one entry per object
   * \param[out] objects fully overwritten; no clusters give no rows
   * \throws InvalidParameter without input cloud
   * \throws InvalidInput for an empty cluster, an index outside the cloud, or a non-finite point
   * (the message names the cluster)
   */
  void
  compute(const std::vector<pcl::PointIndices>& clusters, ObjectFeatures& objects);

private:
  Eigen::Isometry3f ground_T_sensor_{Eigen::Isometry3f::Identity()};
  int bins_{default_object_histogram_bins};
  float intensity_low_{0.0f};
  float intensity_high_{1.0f};
  float min_extent_{0.01f};
  std::vector<Eigen::Vector3f> points_ground_; // scratch
  std::vector<float> intensities_;             // scratch
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/objects/impl/object_features.hpp>
#endif
