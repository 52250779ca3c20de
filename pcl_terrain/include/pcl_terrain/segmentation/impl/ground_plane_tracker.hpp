// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/segmentation/ground_plane_tracker.h>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>
#include <pcl/common/point_tests.h>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_int.hpp>
#include <boost/random/variate_generator.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace pcl_terrain {

namespace detail {

/** \brief MSAC plane fit with exactly the result of pcl::SACSegmentation<PointT> set to
 * SACMODEL_PLANE, SAC_MSAC, the given threshold and iterations, probability 0.99, optimized
 * coefficients and a fixed seed (PCL 1.13: sac_segmentation.hpp, msac.hpp, sac_model.h,
 * sac_model_plane.hpp), without its per-call cost: a model and a consensus object built (and a
 * Mersenne twister seeded) per call, two copies of the indices, a vector of distances written and
 * read back per iteration, points gathered through the indices on every pass.
 * The same random sequence (boost::mt19937 seeded 12345, the same index shuffle), the same float
 * expressions and the same comparisons, so inliers and coefficients are identical; a test checks
 * them against pcl::SACSegmentation bit for bit.
 * \param[in] shuffled, points scratch, overwritten
 * \return false where SACSegmentation gives no model (fewer than 3 points, no good sample)
 */
template <typename PointT>
bool
fitPlaneMsac(const pcl::PointCloud<PointT>& cloud,
             const pcl::Indices& indices,
             double threshold,
             int max_iterations,
             pcl::Indices& shuffled,
             std::vector<Eigen::Vector4f, Eigen::aligned_allocator<Eigen::Vector4f>>& points,
             pcl::Indices& inliers,
             Eigen::Vector4f& coefficients)
{
  inliers.clear();
  const std::size_t n = indices.size();
  if (n < 3)
    return false;
  // SampleConsensusModel: a generator seeded 12345 (the seeded state is copied, not recomputed)
  // and the shuffled copy of the indices.
  static const boost::mt19937 seeded_engine = [] {
    boost::mt19937 engine;
    engine.seed(12345u);
    return engine;
  }();
  boost::mt19937 rng_alg = seeded_engine;
  boost::uniform_int<> rng_dist(0, std::numeric_limits<int>::max());
  boost::variate_generator<boost::mt19937&, boost::uniform_int<>> rng(rng_alg, rng_dist);
  shuffled.assign(indices.begin(), indices.end());

  // (x, y, z, 1) of every point, so that |a·(x, y, z, 1)| is the same 4-float dot product as in
  // SampleConsensusModelPlane::getDistancesToModel, read from contiguous memory.
  points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const PointT& point = cloud[indices[i]];
    points[i] = Eigen::Vector4f(point.x, point.y, point.z, 1.0f);
  }

  // MEstimatorSampleConsensus::computeModel.
  int iterations = 0;
  double best_penalty = std::numeric_limits<double>::max();
  double k = 1.0;
  const double log_probability = std::log(1.0 - 0.99);
  const double one_over_indices = 1.0 / static_cast<double>(n);
  Eigen::Vector4f model, best_model;
  bool found = false;
  unsigned skipped = 0;
  const unsigned max_skip = static_cast<unsigned>(max_iterations) * 10;
  pcl::index_t sample[3];
  while (iterations < k && skipped < max_skip) {
    // SampleConsensusModel::getSamples + SampleConsensusModelPlane::isSampleGood.
    bool good = false;
    for (unsigned check = 0; check < 1000 && !good; ++check) {
      for (std::size_t i = 0; i < 3; ++i)
        std::swap(shuffled[i], shuffled[i + (rng() % (n - i))]);
      std::copy(shuffled.begin(), shuffled.begin() + 3, sample);
      const pcl::Vector3fMapConst p0 = cloud[sample[0]].getVector3fMap();
      const pcl::Vector3fMapConst p1 = cloud[sample[1]].getVector3fMap();
      const pcl::Vector3fMapConst p2 = cloud[sample[2]].getVector3fMap();
      good = !((p1 - p0).cross(p2 - p0).stableNorm() < Eigen::NumTraits<float>::dummy_precision());
    }
    if (!good)
      break;
    // SampleConsensusModelPlane::computeModelCoefficients (its collinearity check is the same
    // as isSampleGood's, so it always succeeds here).
    {
      const pcl::Vector3fMapConst p0 = cloud[sample[0]].getVector3fMap();
      const pcl::Vector3fMapConst p1 = cloud[sample[1]].getVector3fMap();
      const pcl::Vector3fMapConst p2 = cloud[sample[2]].getVector3fMap();
      const Eigen::Vector3f cross = (p1 - p0).cross(p2 - p0);
      const float cross_norm = cross.stableNorm();
      model.head<3>() = cross / cross_norm;
      model[3] = -1.0f * (model.head<3>().dot(p0));
    }
    // The penalty Σ min(d, t) and, for a better model, the inlier count that adapts k.
    double penalty = 0.0;
    int inlier_count = 0;
    for (const auto& point : points) {
      const double distance = std::abs(model.dot(point));
      penalty += std::min(distance, threshold);
      inlier_count += distance <= threshold ? 1 : 0;
    }
    if (penalty < best_penalty) {
      best_penalty = penalty;
      best_model = model;
      found = true;
      const double w = static_cast<double>(inlier_count) * one_over_indices;
      double p_outliers = 1.0 - std::pow(w, 3.0);
      p_outliers = std::max(std::numeric_limits<double>::epsilon(), p_outliers);
      p_outliers = std::min(1.0 - std::numeric_limits<double>::epsilon(), p_outliers);
      k = log_probability / std::log(p_outliers);
    }
    ++iterations;
    if (iterations > max_iterations)
      break;
  }
  if (!found)
    return false;
  for (std::size_t i = 0; i < n; ++i)
    if (static_cast<double>(std::abs(best_model.dot(points[i]))) <= threshold)
      inliers.push_back(indices[i]);

  // SampleConsensusModelPlane::optimizeModelCoefficients: least squares on the inliers.
  Eigen::Vector4f refined = best_model;
  if (inliers.size() > 3) {
    EIGEN_ALIGN16 Eigen::Matrix3f covariance_matrix;
    Eigen::Vector4f xyz_centroid;
    if (pcl::computeMeanAndCovarianceMatrix(cloud, inliers, covariance_matrix, xyz_centroid) != 0) {
      EIGEN_ALIGN16 Eigen::Vector3f::Scalar eigen_value;
      EIGEN_ALIGN16 Eigen::Vector3f eigen_vector;
      pcl::eigen33(covariance_matrix, eigen_value, eigen_vector);
      refined[0] = eigen_vector[0];
      refined[1] = eigen_vector[1];
      refined[2] = eigen_vector[2];
      refined[3] = 0.0f;
      refined[3] = -1.0f * refined.dot(xyz_centroid);
    }
  }
  // SampleConsensusModelPlane::selectWithinDistance with the refined coefficients (strict <).
  inliers.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const float distance = std::abs(refined.dot(points[i]));
    if (distance < threshold)
      inliers.push_back(indices[i]);
  }
  coefficients = refined;
  return true;
}

} // namespace detail

template <typename PointT>
GroundPlaneTracker<PointT>::GroundPlaneTracker(const Parameters& parameters)
: parameters_(parameters)
{
  parameters_.validate();
  reset();
}

template <typename PointT>
void
GroundPlaneTracker<PointT>::reset()
{
  reference_.setZero();
  average_count_ = 1;
  if (parameters_.mounting) {
    const auto& m = *parameters_.mounting;
    const GroundPlane plane = GroundPlane::fromMounting(m.height_m, m.pitch_rad, m.roll_rad);
    reference_ << plane.normal, plane.distance;
  }
}

template <typename PointT>
std::optional<GroundPlane>
GroundPlaneTracker<PointT>::referencePlane() const
{
  const float norm = reference_.head<3>().norm();
  if (!(norm > 0.0f))
    return std::nullopt;
  GroundPlane plane;
  plane.normal = reference_.head<3>() / norm;
  plane.distance = reference_[3] / norm;
  return plane;
}

template <typename PointT>
void
GroundPlaneTracker<PointT>::segment(GroundPlaneEstimate& estimate)
{
  // Fully overwritten, but the inlier buffer is reused from frame to frame.
  pcl::Indices inlier_buffer = std::move(estimate.inliers);
  estimate = GroundPlaneEstimate();
  estimate.inliers = std::move(inlier_buffer);
  estimate.inliers.clear();
  if (!this->initCompute())
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::GroundPlaneTracker::segment] no input cloud set");

  const auto& cloud = *this->input_;
  const std::optional<GroundPlane> reference = referencePlane();

  // Step 1: the points near the reference plane (all finite points if there is none yet).
  candidates_.clear();
  candidates_.reserve(this->indices_->size());
  std::size_t finite = 0;
  for (const auto index : *this->indices_) {
    const PointT& point = cloud[index];
    if (!pcl::isXYZFinite(point))
      continue;
    ++finite;
    if (!reference ||
        std::abs(reference->heightOf(point.getVector3fMap())) <= parameters_.candidate_distance)
      candidates_.push_back(index);
  }
  estimate.candidates = candidates_.size();
  estimate.candidate_fraction =
      finite > 0 ? static_cast<float>(candidates_.size()) / static_cast<float>(finite) : 0.0f;

  // Step 2: MSAC on the candidates (PCL's SACMODEL_PLANE + SAC_MSAC, refined on the inliers).
  GroundPlane fit;
  Eigen::Vector4f coefficients;
  if (detail::fitPlaneMsac(cloud, candidates_, parameters_.msac_distance, parameters_.max_iterations,
                           shuffled_, points_, estimate.inliers, coefficients) &&
      estimate.inliers.size() >= 3) {
    fit = GroundPlane::fromCoefficients(coefficients);
    estimate.fitted = true;
  }
  else {
    estimate.inliers.clear();
  }

  // Step 3: running average of the reference plane, if enough points supported the fit.
  if (estimate.fitted && estimate.candidate_fraction >= parameters_.min_candidate_fraction) {
    Eigen::Vector4f fitted;
    fitted << fit.normal, fit.distance;
    reference_ += (fitted - reference_) / static_cast<float>(average_count_);
    if (parameters_.max_average_count == 0 || average_count_ < parameters_.max_average_count)
      ++average_count_;
    estimate.reference_updated = true;
    estimate.plane = fit;
  }
  else if (reference) {
    estimate.plane = *reference;
  }
  else if (finite > 0) {
    PCL_TERRAIN_THROW(InvalidInput, "no ground plane found: MSAC found no plane among "
                                        << finite << " finite points and there is no reference "
                                                     "plane (set a sensor mounting)");
  }

  if (estimate.fitted) {
    double sum = 0.0, sum_squares = 0.0;
    for (const auto index : estimate.inliers) {
      const double h = fit.heightOf(cloud[index].getVector3fMap());
      sum += h;
      sum_squares += h * h;
    }
    const double n = static_cast<double>(estimate.inliers.size());
    estimate.height_variance = static_cast<float>(std::max(0.0, sum_squares / n - (sum / n) * (sum / n)));
  }
  estimate.ground_T_sensor = estimate.plane.groundFromSensor();
  this->deinitCompute();
}

} // namespace pcl_terrain
