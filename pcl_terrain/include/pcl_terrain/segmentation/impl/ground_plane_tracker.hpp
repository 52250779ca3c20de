// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/segmentation/ground_plane_tracker.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/common/point_tests.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace pcl_terrain {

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
  estimate = GroundPlaneEstimate();
  if (!this->initCompute())
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::GroundPlaneTracker::segment] no input cloud set");

  const auto& cloud = *this->input_;
  const std::optional<GroundPlane> reference = referencePlane();

  // Step 1: the points near the reference plane (all finite points if there is none yet).
  auto candidates = pcl::make_shared<pcl::Indices>();
  candidates->reserve(this->indices_->size());
  std::size_t finite = 0;
  for (const auto index : *this->indices_) {
    const PointT& point = cloud[index];
    if (!pcl::isXYZFinite(point))
      continue;
    ++finite;
    if (!reference ||
        std::abs(reference->heightOf(point.getVector3fMap())) <= parameters_.candidate_distance)
      candidates->push_back(index);
  }
  estimate.candidates = candidates->size();
  estimate.candidate_fraction =
      finite > 0 ? static_cast<float>(candidates->size()) / static_cast<float>(finite) : 0.0f;

  // Step 2: MSAC on the candidates.
  GroundPlane fit;
  if (candidates->size() >= 3) {
    pcl::SACSegmentation<PointT> msac;
    msac.setModelType(pcl::SACMODEL_PLANE);
    msac.setMethodType(pcl::SAC_MSAC);
    msac.setDistanceThreshold(parameters_.msac_distance);
    msac.setMaxIterations(parameters_.max_iterations);
    msac.setOptimizeCoefficients(true);
    msac.setInputCloud(this->input_);
    msac.setIndices(candidates);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    msac.segment(inliers, coefficients);
    if (inliers.indices.size() >= 3 && coefficients.values.size() == 4) {
      fit = GroundPlane::fromCoefficients(Eigen::Vector4f::Map(coefficients.values.data()));
      estimate.fitted = true;
      estimate.inliers = std::move(inliers.indices);
    }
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
