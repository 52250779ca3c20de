// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/objects/object_classifier.h>

#include <chrono>

namespace pcl_terrain {

namespace {

ObjectDetectorParameters
withBinsOf(ObjectDetectorParameters parameters, const ModelSchema& schema, const std::string& source)
{
  parameters.histogram_bins = objectHistogramBinsOf(schema, source);
  return parameters;
}

double
millisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

int
objectHistogramBinsOf(const ModelSchema& schema, const std::string& source)
{
  const int bins = static_cast<int>(schema.feature_names.size()) - 10;
  if (bins < 1 || schema.feature_set != objectFeatureSet(bins))
    PCL_TERRAIN_THROW(InvalidInput, source << ": feature set '" << schema.feature_set
                                           << "'; expected an object model (train --objects)");
  return bins;
}

ObjectClassifier::ObjectClassifier(RandomForest forest, ObjectDetectorParameters parameters, const std::string& source)
: forest_(std::move(forest)), detector_(withBinsOf(parameters, forest_.schema(), source))
{}

ClassifiedObjects
ObjectClassifier::classify(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
                           const pcl::Indices& indices,
                           const Eigen::Isometry3f& ground_T_sensor)
{
  ClassifiedObjects objects;
  auto start = std::chrono::steady_clock::now();
  objects.detected = detector_.detect(cloud, indices, ground_T_sensor);
  objects.detect_ms = millisecondsSince(start);
  start = std::chrono::steady_clock::now();
  const FeatureMatrix& features = objects.detected.features.values;
  objects.probabilities = features.rows() > 0 ? forest_.probabilities(features) : FeatureMatrix(0, forest_.classCount());
  // The most voted class, as RandomForest::predict() gives it, without voting twice.
  for (Eigen::Index o = 0; o < objects.probabilities.rows(); ++o) {
    int best = 0;
    for (int y = 1; y < forest_.classCount(); ++y)
      if (objects.probabilities(o, y) > objects.probabilities(o, best))
        best = y;
    objects.classes.push_back(best);
  }
  objects.classify_ms = millisecondsSince(start);
  return objects;
}

} // namespace pcl_terrain
