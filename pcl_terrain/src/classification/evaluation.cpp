// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/classification/fusion.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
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
    if (!cells.empty())
      result.cells.push_back(cells[static_cast<std::size_t>(rows[i])]);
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

namespace {

std::string
percent(double rate)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << 100.0 * rate;
  return text.str();
}

} // namespace

std::string
ratesMarkdown(const std::vector<std::pair<std::string, const ConfusionMatrix*>>& rows, const std::vector<std::string>& class_names)
{
  std::string table = "| method | classification rate (%) |", separator = "|---|---:|";
  for (const auto& name : class_names) {
    table += " " + name + " (%) |";
    separator += "---:|";
  }
  table += "\n" + separator + "\n";
  for (const auto& [name, confusion] : rows) {
    table += "| " + name + " | " + percent(confusion->classificationRate()) + " |";
    for (std::size_t k = 0; k < class_names.size(); ++k)
      table += " " + percent(confusion->truePositiveRate(static_cast<int>(k))) + " |";
    table += "\n";
  }
  return table;
}

std::vector<std::string>
classUnion(const std::vector<std::string>& a, const std::vector<std::string>& b)
{
  std::vector<std::string> classes = a;
  for (const auto& name : b)
    if (std::find(classes.begin(), classes.end(), name) == classes.end())
      classes.push_back(name);
  std::sort(classes.begin(), classes.end());
  return classes;
}

void
relabelSamples(SampleSet& samples, const std::vector<std::string>& class_names)
{
  std::vector<int> new_index;
  for (const auto& name : samples.schema.class_names) {
    const auto it = std::find(class_names.begin(), class_names.end(), name);
    if (it == class_names.end())
      PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::relabelSamples] class '" << name
                                              << "' of the samples is not among the " << class_names.size() << " new classes");
    new_index.push_back(static_cast<int>(it - class_names.begin()));
  }
  for (int& label : samples.labels)
    label = new_index[static_cast<std::size_t>(label)];
  samples.schema.class_names = class_names;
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

namespace {

/** Trains a forest on the classes present in `train` and returns p(y|x) over all K classes. */
FeatureMatrix
forestProbabilities(const SampleSet& train, const FeatureMatrix& test, const RandomForestParameters& parameters)
{
  const int classes = static_cast<int>(train.schema.class_names.size());
  std::vector<int> present, remap(static_cast<std::size_t>(classes), -1);
  for (int k = 0; k < classes; ++k)
    if (std::find(train.labels.begin(), train.labels.end(), k) != train.labels.end()) {
      remap[static_cast<std::size_t>(k)] = static_cast<int>(present.size());
      present.push_back(k);
    }
  FeatureMatrix result = FeatureMatrix::Zero(test.rows(), classes);
  if (present.size() == 1) {
    result.col(present.front()).setOnes();
    return result;
  }
  ModelSchema schema = train.schema;
  schema.class_names.clear();
  for (const int k : present)
    schema.class_names.push_back(train.schema.class_names[static_cast<std::size_t>(k)]);
  std::vector<int> labels(train.labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
    labels[i] = remap[static_cast<std::size_t>(train.labels[i])];
  const FeatureMatrix p = RandomForest::train(train.values, labels, schema, parameters).probabilities(test);
  for (std::size_t j = 0; j < present.size(); ++j)
    result.col(present[j]) = p.col(static_cast<Eigen::Index>(j));
  return result;
}

int
argmax(const FeatureMatrix& p, Eigen::Index row)
{
  Eigen::Index best = 0;
  p.row(row).maxCoeff(&best);
  return static_cast<int>(best);
}

} // namespace

FusionEvaluation
crossValidateFusion(const SampleSet& lidar,
                    const SampleSet& image,
                    int k,
                    const RandomForestParameters& parameters,
                    bool weighted,
                    float fusion_k,
                    std::uint32_t seed)
{
  if (lidar.schema.class_names != image.schema.class_names)
    PCL_TERRAIN_THROW(InvalidInput, "fusion: the LiDAR and camera samples have other class lists");
  if (lidar.cells.size() != static_cast<std::size_t>(lidar.size()) || image.cells.size() != static_cast<std::size_t>(image.size()))
    PCL_TERRAIN_THROW(InvalidInput, "fusion: samples without grid cells (images?) cannot be fused");
  const int classes = static_cast<int>(image.schema.class_names.size());
  // One fold per grid name, shared by both sensors.
  std::map<std::string, int> grid_index;
  for (const auto* set : {&lidar, &image})
    for (const auto& name : set->group_names)
      grid_index.emplace(name, 0);
  int next = 0;
  for (auto& entry : grid_index)
    entry.second = next++;
  const std::vector<int> folds = groupFolds(next, k, seed);
  const auto foldOf = [&](const SampleSet& set, int row) {
    return folds[static_cast<std::size_t>(
        grid_index.at(set.group_names[static_cast<std::size_t>(set.groups[static_cast<std::size_t>(row)])]))];
  };
  FusionEvaluation result;
  result.image_only = ConfusionMatrix(classes);
  result.lidar_only = ConfusionMatrix(classes);
  result.fused = ConfusionMatrix(classes);
  for (int fold = 0; fold < k; ++fold) {
    std::vector<int> lidar_train, lidar_test, image_train, image_test;
    for (int i = 0; i < lidar.size(); ++i)
      (foldOf(lidar, i) == fold ? lidar_test : lidar_train).push_back(i);
    for (int i = 0; i < image.size(); ++i)
      (foldOf(image, i) == fold ? image_test : image_train).push_back(i);
    if (image_test.empty())
      continue;
    if (lidar_train.empty() || image_train.empty())
      PCL_TERRAIN_THROW(InvalidInput, "fusion: fold " << fold << " leaves a sensor without training samples");
    const SampleSet image_test_set = image.subset(image_test);
    const SampleSet lidar_test_set = lidar.subset(lidar_test);
    const FeatureMatrix p_image = forestProbabilities(image.subset(image_train), image_test_set.values, parameters);
    const FeatureMatrix p_lidar = forestProbabilities(lidar.subset(lidar_train), lidar_test_set.values, parameters);
    std::map<std::pair<std::string, int>, int> lidar_row; // (grid, cell) → row of p_lidar
    for (int i = 0; i < lidar_test_set.size(); ++i)
      lidar_row[{lidar.group_names[static_cast<std::size_t>(lidar_test_set.groups[static_cast<std::size_t>(i)])],
                 lidar_test_set.cells[static_cast<std::size_t>(i)]}] = i;
    const int n = image_test_set.size();
    CellProbabilities scan, camera;
    scan.values = FeatureMatrix::Zero(n, classes);
    scan.seen.assign(static_cast<std::size_t>(n), false);
    camera.values = p_image;
    camera.seen.assign(static_cast<std::size_t>(n), true);
    for (int i = 0; i < n; ++i) {
      const auto it = lidar_row.find({image.group_names[static_cast<std::size_t>(image_test_set.groups[static_cast<std::size_t>(i)])],
                                      image_test_set.cells[static_cast<std::size_t>(i)]});
      if (it != lidar_row.end()) {
        scan.values.row(i) = p_lidar.row(it->second);
        scan.seen[static_cast<std::size_t>(i)] = true;
        ++result.cells_with_lidar;
      }
    }
    const CellProbabilities fused = fuseCellProbabilities(scan, camera, weighted ? FusionMethod::weighted_sum : FusionMethod::maximum,
                                                          fusion_k, n, classes);
    const CellProbabilities lidar_alone = fuseCellProbabilities(scan, {}, FusionMethod::weighted_sum, 0.0f, n, classes);
    for (int i = 0; i < n; ++i) {
      const int truth = image_test_set.labels[static_cast<std::size_t>(i)];
      result.image_only.add(truth, argmax(p_image, i));
      result.lidar_only.add(truth, argmax(lidar_alone.values, i));
      result.fused.add(truth, argmax(fused.values, i));
    }
    result.cells += n;
  }
  return result;
}

} // namespace pcl_terrain
