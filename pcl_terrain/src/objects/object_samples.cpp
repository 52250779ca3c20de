// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/objects/object_samples.h>

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

namespace pcl_terrain {

namespace {

// The most frequent value of `values` and its count (ties: the smallest value).
std::pair<int, long>
majority(const std::unordered_map<int, long>& counts)
{
  std::pair<int, long> best{-1, 0};
  for (const auto& [value, count] : counts)
    if (count > best.second || (count == best.second && value < best.first))
      best = {value, count};
  return best;
}

void
requireIndex(int index, const std::vector<int>& instance, const char* where)
{
  if (index < 0 || static_cast<std::size_t>(index) >= instance.size())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] point " << index << " has no truth: the truth holds "
                                        << instance.size() << " points; expected one entry per cloud point");
}

} // namespace

double
ClusteringScores::purity() const
{
  return clustered_points > 0 ? static_cast<double>(pure_points) / static_cast<double>(clustered_points)
                              : std::numeric_limits<double>::quiet_NaN();
}

double
ClusteringScores::completeness() const
{
  return object_points > 0 ? static_cast<double>(complete_points) / static_cast<double>(object_points)
                           : std::numeric_limits<double>::quiet_NaN();
}

ClusteringScores&
ClusteringScores::operator+=(const ClusteringScores& other)
{
  clustered_points += other.clustered_points;
  pure_points += other.pure_points;
  object_points += other.object_points;
  complete_points += other.complete_points;
  return *this;
}

ClusteringScores
scoreClustering(const std::vector<pcl::PointIndices>& clusters,
                const std::vector<int>& instance,
                const pcl::Indices& candidates)
{
  constexpr const char* where = "pcl_terrain::scoreClustering";
  ClusteringScores scores;
  // Per true object: its candidate points, and its points per cluster.
  std::unordered_map<int, long> object_size;
  for (const auto index : candidates) {
    requireIndex(index, instance, where);
    if (instance[static_cast<std::size_t>(index)] >= 0)
      ++object_size[instance[static_cast<std::size_t>(index)]];
  }
  std::unordered_map<int, long> best_overlap;
  for (const auto& cluster : clusters) {
    std::unordered_map<int, long> overlap;
    for (const auto index : cluster.indices) {
      requireIndex(index, instance, where);
      ++overlap[instance[static_cast<std::size_t>(index)]];
    }
    scores.clustered_points += static_cast<long>(cluster.indices.size());
    scores.pure_points += majority(overlap).second;
    for (const auto& [object, count] : overlap)
      if (object >= 0)
        best_overlap[object] = std::max(best_overlap[object], count);
  }
  for (const auto& [object, size] : object_size) {
    scores.object_points += size;
    const auto found = best_overlap.find(object);
    scores.complete_points += found == best_overlap.end() ? 0 : std::min(found->second, size);
  }
  return scores;
}

ObjectSampleCollector::ObjectSampleCollector(int bins, const std::vector<std::string>& class_names)
{
  check::atLeast("pcl_terrain::ObjectSampleCollector", "histogram_bins", bins, 1);
  if (class_names.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::ObjectSampleCollector] class_names is empty; expected at least one class");
  samples_.schema = objectModelSchema(bins, class_names);
  samples_.values.resize(0, static_cast<Eigen::Index>(samples_.schema.feature_names.size()));
}

int
ObjectSampleCollector::add(const std::string& source,
                           const std::vector<pcl::PointIndices>& clusters,
                           const ObjectFeatures& features,
                           const ObjectTruth& truth,
                           const pcl::Indices& candidates)
{
  constexpr const char* where = "pcl_terrain::ObjectSampleCollector::add";
  if (features.values.rows() != static_cast<Eigen::Index>(clusters.size()))
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] " << source << ": " << features.values.rows() << " feature rows for "
                                        << clusters.size() << " clusters; expected one row per cluster");
  if (features.values.cols() != samples_.values.cols())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] " << source << ": " << features.values.cols()
                                        << " feature columns; expected " << samples_.values.cols() << " ("
                                        << samples_.schema.feature_set << ")");
  if (truth.object_class.size() != truth.instance.size())
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] " << source << ": " << truth.instance.size() << " instances but "
                                        << truth.object_class.size() << " object classes; expected one of each per point");
  scores_ += scoreClustering(clusters, truth.instance, candidates);

  // The truth's class indices in the collector's class order (-1: not collected).
  std::vector<int> label_of(truth.class_names.size(), no_class);
  const auto& names = samples_.schema.class_names;
  for (std::size_t k = 0; k < truth.class_names.size(); ++k) {
    const auto found = std::find(names.begin(), names.end(), truth.class_names[k]);
    if (found != names.end())
      label_of[k] = static_cast<int>(found - names.begin());
  }

  std::vector<int> rows;
  std::vector<int> labels;
  std::vector<int> groups;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    std::unordered_map<int, long> overlap;
    for (const auto index : clusters[c].indices)
      ++overlap[truth.instance[static_cast<std::size_t>(index)]];
    const int object = majority(overlap).first;
    if (object < 0)
      continue;
    std::unordered_map<int, long> classes;
    for (const auto index : clusters[c].indices)
      if (truth.instance[static_cast<std::size_t>(index)] == object)
        ++classes[truth.object_class[static_cast<std::size_t>(index)]];
    const int truth_class = majority(classes).first;
    if (truth_class < 0 || static_cast<std::size_t>(truth_class) >= label_of.size() ||
        label_of[static_cast<std::size_t>(truth_class)] == no_class)
      continue;
    const std::string object_name = source + "#" + std::to_string(object);
    const auto [entry, inserted] = group_of_object_.emplace(object_name, static_cast<int>(samples_.group_names.size()));
    if (inserted)
      samples_.group_names.push_back(object_name);
    rows.push_back(static_cast<int>(c));
    labels.push_back(label_of[static_cast<std::size_t>(truth_class)]);
    groups.push_back(entry->second);
  }

  const Eigen::Index before = samples_.values.rows();
  samples_.values.conservativeResize(before + static_cast<Eigen::Index>(rows.size()), Eigen::NoChange);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    samples_.values.row(before + static_cast<Eigen::Index>(i)) = features.values.row(rows[i]);
    samples_.labels.push_back(labels[i]);
    samples_.groups.push_back(groups[i]);
    samples_.cells.push_back(-1);
  }
  return static_cast<int>(rows.size());
}

} // namespace pcl_terrain
