// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <random>
#include <sstream>

namespace pcl_terrain {

SampleSet
SampleSet::subset(const std::vector<int>& rows) const
{
  SampleSet result;
  result.schema = schema;
  result.group_names = group_names;
  result.values.resize(static_cast<Eigen::Index>(rows.size()), values.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    result.values.row(static_cast<Eigen::Index>(i)) = values.row(rows[i]);
    result.labels.push_back(labels[static_cast<std::size_t>(rows[i])]);
    result.groups.push_back(groups[static_cast<std::size_t>(rows[i])]);
  }
  return result;
}

std::string
confusionMarkdown(const ConfusionMatrix& confusion, const std::vector<std::string>& class_names)
{
  const Eigen::MatrixXd& counts = confusion.counts();
  std::ostringstream out;
  out << "| true \\ predicted |";
  for (const auto& name : class_names)
    out << ' ' << name << " |";
  out << " samples | TP rate % |\n|---|";
  for (std::size_t i = 0; i < class_names.size(); ++i)
    out << "---:|";
  out << "---:|---:|\n";
  out << std::fixed << std::setprecision(1);
  for (int r = 0; r < counts.rows(); ++r) {
    out << "| " << class_names[static_cast<std::size_t>(r)] << " |";
    for (int c = 0; c < counts.cols(); ++c)
      out << ' ' << static_cast<long>(counts(r, c)) << " |";
    const double rate = confusion.truePositiveRate(r);
    out << ' ' << static_cast<long>(counts.row(r).sum()) << " | ";
    if (std::isnan(rate))
      out << "– |\n";
    else
      out << 100.0 * rate << " |\n";
  }
  out << "\nClassification rate (mean per-class true-positive rate): " << 100.0 * confusion.classificationRate()
      << " %; accuracy: " << 100.0 * confusion.accuracy() << " %; " << static_cast<long>(counts.sum()) << " samples.\n";
  return out.str();
}

std::vector<int>
groupFolds(int group_count, int k, std::uint32_t seed)
{
  check::atLeast("pcl_terrain::groupFolds", "k", k, 2);
  if (group_count < k)
    PCL_TERRAIN_THROW(InvalidInput, k << "-fold cross-validation needs at least " << k << " groups (grids, images or tiles); the data have "
                                      << group_count);
  std::vector<int> order(static_cast<std::size_t>(group_count));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng{seed};
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> folds(static_cast<std::size_t>(group_count));
  for (std::size_t i = 0; i < order.size(); ++i)
    folds[static_cast<std::size_t>(order[i])] = static_cast<int>(i) % k;
  return folds;
}

ConfusionMatrix
crossValidate(const SampleSet& samples, int k, const TrainPredict& train_predict, std::uint32_t seed)
{
  if (samples.size() == 0)
    PCL_TERRAIN_THROW(InvalidInput, "cross-validation: empty sample set");
  const std::vector<int> folds = groupFolds(static_cast<int>(samples.group_names.size()), k, seed);
  ConfusionMatrix confusion(static_cast<int>(samples.schema.class_names.size()));
  for (int fold = 0; fold < k; ++fold) {
    std::vector<int> train_rows, test_rows;
    for (int i = 0; i < samples.size(); ++i)
      (folds[static_cast<std::size_t>(samples.groups[static_cast<std::size_t>(i)])] == fold ? test_rows : train_rows)
          .push_back(i);
    if (test_rows.empty())
      continue;
    if (train_rows.empty())
      PCL_TERRAIN_THROW(InvalidInput, "cross-validation: fold " << fold << " leaves no training samples");
    const SampleSet test = samples.subset(test_rows);
    const std::vector<int> predicted = train_predict(samples.subset(train_rows), test.values);
    for (std::size_t i = 0; i < predicted.size(); ++i)
      confusion.add(test.labels[i], predicted[i]);
  }
  return confusion;
}

TrainPredict
forestTrainPredict(const RandomForestParameters& parameters)
{
  return [parameters](const SampleSet& train, const FeatureMatrix& test) {
    // Train on the classes present in this fold; map the forest's classes back afterwards.
    std::vector<int> present;
    for (int k = 0; k < static_cast<int>(train.schema.class_names.size()); ++k)
      if (std::find(train.labels.begin(), train.labels.end(), k) != train.labels.end())
        present.push_back(k);
    ModelSchema schema = train.schema;
    schema.class_names.clear();
    std::vector<int> remap(train.schema.class_names.size(), -1);
    for (std::size_t i = 0; i < present.size(); ++i) {
      schema.class_names.push_back(train.schema.class_names[static_cast<std::size_t>(present[i])]);
      remap[static_cast<std::size_t>(present[i])] = static_cast<int>(i);
    }
    std::vector<int> labels(train.labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i)
      labels[i] = remap[static_cast<std::size_t>(train.labels[i])];
    const RandomForest forest = RandomForest::train(train.values, labels, schema, parameters);
    std::vector<int> predicted = forest.predict(test);
    for (int& p : predicted)
      p = present[static_cast<std::size_t>(p)];
    return predicted;
  };
}

} // namespace pcl_terrain
