// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/pipeline/frame_objects.h>

#include <numeric>

namespace pcl_terrain {

namespace {

pcl::Indices
allPoints(const LidarGridFrame& frame)
{
  pcl::Indices all(frame.valid->size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

} // namespace

DetectedObjects
detectObjects(const LidarGridFrame& frame, ObjectDetector& detector)
{
  return detector.detect(frame.valid, allPoints(frame), frame.ground.ground_T_sensor);
}

ClassifiedObjects
classifyObjects(const LidarGridFrame& frame, ObjectClassifier& classifier)
{
  return classifier.classify(frame.valid, allPoints(frame), frame.ground.ground_T_sensor);
}

} // namespace pcl_terrain
