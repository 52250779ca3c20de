// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/common/terrain_classes.h>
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

std::vector<int>
objectLabelsOfCells(const TerrainGrid& grid, const ClassifiedObjects& objects)
{
  std::vector<int> labels(static_cast<std::size_t>(grid.size()), no_class);
  std::vector<float> certainty(labels.size(), 0.0f);
  const auto& boxes = objects.detected.features.boxes;
  for (std::size_t o = 0; o < boxes.size(); ++o) {
    const auto corners = boxes[o].footprint();
    const Polygon2f footprint(corners.begin(), corners.end());
    const int label = objects.classes[o];
    const float p = objects.probabilities(static_cast<Eigen::Index>(o), label);
    for (int cell = 0; cell < grid.size(); ++cell) {
      const Eigen::Vector3f centre = grid.cellCentre(cell);
      const auto c = static_cast<std::size_t>(cell);
      if (p > certainty[c] && pointInPolygon(footprint, centre.x(), centre.y())) {
        labels[c] = label;
        certainty[c] = p;
      }
    }
  }
  return labels;
}

} // namespace pcl_terrain
