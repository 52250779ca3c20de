// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// Ground-plane tracking (§4.3.2, Tab. 4.5: 0.1 ms per frame in the dissertation) on the filtered
// frame, in the steady state (the reference plane already tracked), beside a plain
// pcl::SACSegmentation MSAC fit of the whole filtered cloud, as PCL would find a ground plane.
// Before timing: the tracker's fit must be exactly what PCL's MSAC gives on the tracker's
// candidate points, and the same plane as the plain fit of the whole cloud.

#include <benchmark_inputs.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace {

using pcl_terrain::GroundPlane;
using pcl_terrain_test::StagedFrame;

// PCL's MSAC with the tracker's settings (plane, 0.1 m, 100 iterations, refined coefficients).
pcl::SACSegmentation<pcl::PointXYZI>
stockMsac(const pcl_terrain::GroundPlaneTrackerParameters& parameters)
{
  pcl::SACSegmentation<pcl::PointXYZI> msac;
  msac.setModelType(pcl::SACMODEL_PLANE);
  msac.setMethodType(pcl::SAC_MSAC);
  msac.setDistanceThreshold(parameters.msac_distance);
  msac.setMaxIterations(parameters.max_iterations);
  msac.setOptimizeCoefficients(true);
  return msac;
}

GroundPlane
stockFit(const StagedFrame& frame, const pcl::IndicesPtr& indices, pcl::PointIndices& inliers)
{
  auto msac = stockMsac(frame.ground_parameters);
  msac.setInputCloud(frame.valid);
  msac.setIndices(indices);
  pcl::ModelCoefficients coefficients;
  msac.segment(inliers, coefficients);
  if (coefficients.values.size() != 4)
    pcl_terrain_test::benchmarkFailure(frame.name + ": stock MSAC finds no plane");
  return GroundPlane::fromCoefficients(Eigen::Vector4f::Map(coefficients.values.data()));
}

void
checkSameOutput(const StagedFrame& frame)
{
  // The tracker's step 2 is PCL's MSAC on the candidates: the same inliers, the same plane.
  pcl_terrain::GroundPlaneTracker<pcl::PointXYZI> tracker(frame.ground_parameters);
  tracker.setInputCloud(frame.valid);
  tracker.setIndices(frame.kept);
  pcl_terrain::GroundPlaneEstimate estimate;
  for (int i = 0; i < 10; ++i)
    tracker.segment(estimate);
  const GroundPlane reference = *tracker.referencePlane();
  tracker.segment(estimate);
  auto candidates = pcl::make_shared<pcl::Indices>();
  for (const auto index : *frame.kept)
    if (std::abs(reference.heightOf((*frame.valid)[index].getVector3fMap())) <=
        frame.ground_parameters.candidate_distance)
      candidates->push_back(index);
  pcl::PointIndices on_candidates;
  const GroundPlane candidate_fit = stockFit(frame, candidates, on_candidates);
  if (on_candidates.indices != estimate.inliers || !candidate_fit.normal.isApprox(estimate.plane.normal, 1e-6f) ||
      std::abs(candidate_fit.distance - estimate.plane.distance) > 1e-6f)
    pcl_terrain_test::benchmarkFailure(frame.name + ": the tracker's fit differs from PCL's MSAC on its candidates");

  // And the plain fit of the whole cloud finds the same ground (no wall larger than it here).
  pcl::PointIndices on_all;
  const GroundPlane plain = stockFit(frame, frame.kept, on_all);
  const float angle = std::acos(std::min(1.0f, std::abs(plain.normal.dot(estimate.plane.normal))));
  if (angle > 0.02f || std::abs(plain.distance - estimate.plane.distance) > 0.03f)
    pcl_terrain_test::benchmarkFailure(frame.name + ": the plain MSAC fit and the tracker disagree on the ground (" +
                                       std::to_string(angle) + " rad)");
}

void
registerFrame(const StagedFrame& frame)
{
  checkSameOutput(frame);
  const auto points = static_cast<std::int64_t>(frame.kept->size());

  pcl_terrain_test::registerStage("ground/" + frame.name + "/ours_tracker", points, [&frame] {
    pcl_terrain::GroundPlaneTracker<pcl::PointXYZI> tracker(frame.ground_parameters);
    tracker.setInputCloud(frame.valid);
    tracker.setIndices(frame.kept);
    pcl_terrain::GroundPlaneEstimate estimate;
    for (int i = 0; i < 10; ++i) // steady state: the reference is tracked
      tracker.segment(estimate);
    return [tracker, estimate]() mutable {
      tracker.segment(estimate);
      return estimate.plane.distance;
    };
  });

  pcl_terrain_test::registerStage("ground/" + frame.name + "/pcl_msac", points, [&frame] {
    return [&frame, msac = stockMsac(frame.ground_parameters), inliers = pcl::PointIndices(),
            coefficients = pcl::ModelCoefficients()]() mutable {
      msac.setInputCloud(frame.valid);
      msac.setIndices(frame.kept);
      msac.segment(inliers, coefficients);
      return coefficients.values.data();
    };
  });
}

} // namespace

int
main(int argc, char** argv)
{
  return pcl_terrain_test::runStageBenchmarks(argc, argv, registerFrame);
}
