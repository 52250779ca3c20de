// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/classification/forest_tuning.h>
#include <pcl_terrain/common/parameter_check.h>

namespace pcl_terrain {

namespace {

constexpr const char* where = "pcl_terrain::ForestTuningOptions";

void
requireCandidates(const std::string& name, const std::vector<int>& values)
{
  if (values.empty())
    throw InvalidParameter("[" + std::string(where) + "] " + name + " is empty; expected at least one candidate", name,
                           __FILE__, where, __LINE__);
}

} // namespace

void
ForestTuningOptions::validate(const std::string& prefix) const
{
  requireCandidates(prefix + "active_feature_counts", active_feature_counts);
  requireCandidates(prefix + "max_depths", max_depths);
  requireCandidates(prefix + "min_sample_counts", min_sample_counts);
  for (const int value : active_feature_counts)
    check::atLeast(where, prefix + "active_feature_counts[]", value, 0);
  for (const int value : max_depths)
    check::inRange(where, prefix + "max_depths[]", value, 1, 64);
  for (const int value : min_sample_counts)
    check::atLeast(where, prefix + "min_sample_counts[]", value, 1);
  check::atLeast(where, prefix + "folds", folds, 2);
  check::atLeast(where, prefix + "tree_count", tree_count, 1);
}

ForestTuning
tuneForest(const SampleSet& training, const RandomForestParameters& base, const ForestTuningOptions& options)
{
  options.validate();
  base.validate();
  ForestTuning tuning;
  tuning.best = base;
  double best_rate = -1.0;
  for (const int active : options.active_feature_counts)
    for (const int depth : options.max_depths)
      for (const int min_samples : options.min_sample_counts) {
        RandomForestParameters candidate = base;
        candidate.active_feature_count = active;
        candidate.max_depth = depth;
        candidate.min_sample_count = min_samples;
        RandomForestParameters inner = candidate;
        inner.tree_count = options.tree_count;
        const double rate =
            crossValidate(training, options.folds, forestTrainPredict(inner), options.seed).classificationRate();
        tuning.candidates.push_back({candidate, rate});
        if (rate > best_rate) {
          best_rate = rate;
          tuning.best = candidate;
        }
      }
  return tuning;
}

TrainPredict
tunedForestTrainPredict(const RandomForestParameters& base, const ForestTuningOptions& options)
{
  return [base, options](const SampleSet& train, const FeatureMatrix& test) {
    return forestTrainPredict(tuneForest(train, base, options).best)(train, test);
  };
}

} // namespace pcl_terrain
