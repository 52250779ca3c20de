// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/objects/object_detector.h>

#include <cmath>

namespace pcl_terrain {

void
ObjectDetectorParameters::validate(const std::string& prefix) const
{
  const char* where = "pcl_terrain::ObjectDetectorParameters";
  if (!std::isfinite(min_height_m))
    check::detail::fail(where, prefix + "min_height_m", min_height_m, "a finite value");
  check::greater(where, prefix + "cluster_tolerance_m", cluster_tolerance_m, 0.0);
  check::atLeast(where, prefix + "min_cluster_size", min_cluster_size, 1);
  check::atLeast(where, prefix + "max_cluster_size", max_cluster_size, min_cluster_size);
  check::atLeast(where, prefix + "histogram_bins", histogram_bins, 1);
  if (!std::isfinite(intensity_low))
    check::detail::fail(where, prefix + "intensity_low", intensity_low, "a finite value");
  check::greater(where, prefix + "intensity_high", intensity_high, intensity_low);
}

ObjectDetector::ObjectDetector(const ObjectDetectorParameters& parameters) : parameters_(parameters)
{
  parameters_.validate();
  above_ground_.setMinHeight(parameters_.min_height_m);
  clusterer_.setClusterTolerance(parameters_.cluster_tolerance_m);
  clusterer_.setMinClusterSize(parameters_.min_cluster_size);
  clusterer_.setMaxClusterSize(parameters_.max_cluster_size);
  features_.setHistogramBins(parameters_.histogram_bins);
  features_.setIntensityRange(parameters_.intensity_low, parameters_.intensity_high);
}

DetectedObjects
ObjectDetector::detect(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
                       const pcl::Indices& indices,
                       const Eigen::Isometry3f& ground_T_sensor)
{
  DetectedObjects objects;
  const auto considered = pcl::make_shared<pcl::Indices>(indices);
  above_ground_.setInputCloud(cloud);
  above_ground_.setIndices(considered);
  above_ground_.setGroundTransform(ground_T_sensor);
  above_ground_.filter(objects.candidates);

  clusterer_.setInputCloud(cloud);
  clusterer_.setIndices(pcl::make_shared<pcl::Indices>(objects.candidates));
  clusterer_.extract(objects.clusters);

  features_.setInputCloud(cloud);
  features_.setGroundTransform(ground_T_sensor);
  features_.compute(objects.clusters, objects.features);
  return objects;
}

} // namespace pcl_terrain
