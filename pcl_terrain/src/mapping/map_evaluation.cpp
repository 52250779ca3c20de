// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/mapping/map_evaluation.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

PointLabelTruth::PointLabelTruth(int classes, double resolution, const TerrainMap::Position& anchor)
: classes_(classes), resolution_(resolution), anchor_(anchor)
{
  if (classes < 1 || !(resolution > 0.0) || !anchor.allFinite())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::PointLabelTruth] classes = " << classes << ", resolution = "
                                            << resolution << ", anchor = (" << anchor.x() << ", " << anchor.y()
                                            << "); expected classes >= 1, resolution > 0 and a finite anchor");
}

std::int64_t
PointLabelTruth::keyOf(const TerrainMap::Position& position) const
{
  // 2^31 cells per axis: at 20 cm, 430 000 km, far beyond any map's size limit.
  const auto ix = static_cast<std::int64_t>(std::floor((position.x() - anchor_.x()) / resolution_));
  const auto iy = static_cast<std::int64_t>(std::floor((position.y() - anchor_.y()) / resolution_));
  // Packed as unsigned: shifting a negative iy (a cell below the anchor) is undefined in C++17.
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(iy) << 32 ^ (static_cast<std::uint64_t>(ix) & 0xFFFFFFFFull));
}

void
PointLabelTruth::add(const Eigen::Ref<const Eigen::Matrix2Xd>& positions, const std::vector<int>& labels)
{
  if (labels.size() != static_cast<std::size_t>(positions.cols()))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::PointLabelTruth::add] " << labels.size() << " labels for "
                                                                          << positions.cols() << " points; expected one per point");
  for (Eigen::Index i = 0; i < positions.cols(); ++i) {
    const int label = labels[static_cast<std::size_t>(i)];
    if (label == no_class)
      continue;
    if (label < 0 || label >= classes_)
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::PointLabelTruth::add] point " << i << " has label " << label
                                                                                  << "; expected 0 to " << classes_ - 1
                                                                                  << " or no_class");
    if (!positions.col(i).allFinite())
      continue;
    auto& counts = votes_[keyOf(positions.col(i))];
    counts.resize(static_cast<std::size_t>(classes_), 0u);
    ++counts[static_cast<std::size_t>(label)];
  }
}

int
PointLabelTruth::classAt(const TerrainMap::Position& position) const
{
  const auto found = votes_.find(keyOf(position));
  if (found == votes_.end())
    return no_class;
  const auto& counts = found->second;
  return static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
}

ConfusionMatrix
scoreTerrainMap(const TerrainMap& map, const std::function<int(const TerrainMap::Position&)>& true_class)
{
  ConfusionMatrix confusion(map.classCount());
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int label = map.mostProbableClass(it.linearIndex());
    if (label != no_class)
      confusion.add(true_class(map.position(*it)), label);
  }
  return confusion;
}

ElevationScore
scoreElevation(const TerrainMap& map,
               const std::function<float(const TerrainMap::Position&)>& true_height,
               float obstacle_height)
{
  if (!(obstacle_height >= 0.0f) || !std::isfinite(obstacle_height))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::scoreElevation] obstacle_height = " << obstacle_height
                                                                                          << "; expected a finite τ >= 0");
  ElevationScore score;
  double squared = 0.0;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const float h = map.heights()[it.linearIndex()];
    if (!std::isfinite(h))
      continue;
    const float truth = true_height(map.position(*it));
    if (!std::isfinite(truth))
      continue;
    ++score.height_cells;
    squared += static_cast<double>(h - truth) * static_cast<double>(h - truth);
    const bool is_obstacle = truth > obstacle_height, mapped = h > obstacle_height;
    score.true_obstacles += is_obstacle;
    score.mapped_obstacles += mapped;
    score.correct_obstacles += is_obstacle && mapped;
  }
  if (score.height_cells > 0)
    score.rmse_m = std::sqrt(squared / score.height_cells);
  if (score.mapped_obstacles > 0)
    score.obstacle_precision = static_cast<double>(score.correct_obstacles) / score.mapped_obstacles;
  if (score.true_obstacles > 0)
    score.obstacle_recall = static_cast<double>(score.correct_obstacles) / score.true_obstacles;
  return score;
}

} // namespace pcl_terrain
