// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The data and forest options shared by `pcl_terrain train` and `pcl_terrain evaluate`.

#include "input_files.h"

#include <pcl_terrain/classification/forest_tuning.h>
#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/training/object_data.h>
#include <pcl_terrain/training/spatial_data.h>
#include <pcl_terrain/training/training_data.h>

#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/** \brief Options that say which samples to load and how to train a forest. */
struct TrainingOptions {
  training::TrainingDataOptions data;
  std::string features; // -f as given; empty: resolveFeatureSet() picks by the inputs
  std::vector<std::string> class_map; // raw=class
  RandomForestParameters forest;
  bool tune{false}; ///< choose active features, depth and min samples by inner cross-validation (tuneForest())
};

/** \brief The feature sets `-f` accepts: the LiDAR sets (the dissertation's first), then the image
 * descriptors (image_feature_set_names). */
inline std::vector<std::string>
featureSetChoices()
{
  std::vector<std::string> sets(lidar_feature_set_names.begin(), lidar_feature_set_names.end());
  sets.insert(sets.end(), image_feature_set_names.begin(), image_feature_set_names.end());
  return sets;
}

/** \brief Adds the data options (feature set, classes, label map…) to a subcommand. */
inline void
addTrainingDataOptions(CLI::App* command, TrainingOptions& options)
{
  // The help lists exactly what the check accepts.
  const std::vector<std::string> sets = featureSetChoices();
  std::string listed = sets.front() + " (Eq. 4.4)";
  for (std::size_t i = 1; i < sets.size(); ++i)
    listed += (i + 1 < sets.size() ? ", " : " or ") + sets[i];
  command->add_option("-f,--features", options.features,
                      "Feature set: " + listed + " (default: " + recommended_image_feature_set +
                          " for folders of class folders of images, " + recommended_lidar_feature_set +
                          " for clouds and drives, lidar for cell tables)")
      ->check(CLI::IsMember(sets));
  command->add_option("--ltp-threshold", options.data.image.ltp_threshold, "LTP threshold k (Eq. 2.5)")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  command->add_option("--tsurf-scale", options.data.image.tsurf_scale, "TSURF scale sigma, pixels (window 20 sigma)")
      ->capture_default_str()
      ->check(CLI::Range(0.5f, 1000.0f));
  command->add_flag("--tsurf-isolated", options.data.image.tsurf_isolated,
                    "TSURF of the cell patch alone: pixels outside the cell count as its mean grey (Tab. 4.4)");
  command->add_option("--ground-resolution", options.data.image.ground_resolution_mm,
                      "colour_texture_rectified: millimetres of ground per pixel of the rectified view")
      ->capture_default_str()
      ->check(CLI::Range(0.5f, 100.0f));
  command->add_option("--classes", options.data.classes,
                      "Classes in model order, comma-separated (default: all found but obstacle, sorted)")
      ->delimiter(',');
  command->add_option("--map", options.class_map, "Rename a class: RAW=CLASS (repeat, or comma-separated)")
      ->delimiter(',');
  command->add_option("--labels", options.data.read.label_map,
                      "Label map of labelled clouds: semantickitti, rellis3d, fx6sim or a YAML file");
  command->add_option("--intensity-scale", options.data.read.intensity_scale, "Multiply cloud intensities by this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("-c,--config", options.data.config_file, "Pipeline parameters for labelled clouds (YAML)");
  command->add_option("--tile-size", options.data.tile_size_m,
                      "Group cells by square tiles of this side (m) instead of by grid: spatially disjoint folds")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--max-image-pixels", options.data.max_image_pixels,
                      "Refuse training images with more pixels than this (checked before decoding)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

/** \brief Adds the forest parameters. */
inline void
addForestOptions(CLI::App* command, TrainingOptions& options)
{
  command->add_option("--trees", options.forest.tree_count, "Number of trees")->capture_default_str()->check(CLI::PositiveNumber);
  command->add_option("--max-depth", options.forest.max_depth, "Maximum tree depth")->capture_default_str()->check(CLI::Range(1, 64));
  command->add_option("--min-samples", options.forest.min_sample_count, "Smallest node that is still split")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--active-features", options.forest.active_feature_count,
                      "Candidate features per split (0: round(sqrt(D)))")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--balance", options.forest.balance_classes,
                    "Class-balanced forest: every class weighs the same (RTrees priors 1 / class count)");
  command->add_flag("--tune", options.tune,
                    "Choose --active-features, --max-depth and --min-samples by 3-fold cross-validation over the "
                    "training groups (candidates 0|8, 12|25, 2|8; 50 trees each)");
}

/** \brief The forest parameters to train with: `options.forest`, or with --tune those tuneForest()
 * chooses on `samples` (printed). */
inline RandomForestParameters
chosenForestParameters(const TrainingOptions& options, const SampleSet& samples)
{
  if (!options.tune)
    return options.forest;
  const ForestTuningOptions tuning_options;
  std::cout << "Tuning the forest by " << tuning_options.folds << "-fold cross-validation over " << samples.group_names.size()
            << " groups\n"
            << std::flush;
  const ForestTuning tuning = tuneForest(samples, options.forest, tuning_options);
  for (const auto& candidate : tuning.candidates)
    std::cout << "  active " << candidate.parameters.active_feature_count << ", depth " << candidate.parameters.max_depth
              << ", min samples " << candidate.parameters.min_sample_count << ": rate " << 100.0 * candidate.rate << " %\n";
  std::cout << "  chosen: active " << tuning.best.active_feature_count << ", depth " << tuning.best.max_depth
            << ", min samples " << tuning.best.min_sample_count << "\n";
  return tuning.best;
}

/** \brief The feature set into the data options: -f, or training::defaultFeatureSet() of the inputs. */
inline void
resolveFeatureSet(TrainingOptions& options, const std::vector<std::string>& inputs)
{
  options.data.features = options.features.empty() ? training::defaultFeatureSet(inputs) : options.features;
}

/** \brief Resolves --map into the data options. \throws InvalidParameter for an entry without '=' */
inline void
resolveClassMap(TrainingOptions& options)
{
  for (const auto& entry : options.class_map) {
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size())
      PCL_TERRAIN_THROW(InvalidParameter, "--map " << entry << "; expected RAW=CLASS");
    options.data.class_map[entry.substr(0, equals)] = entry.substr(equals + 1);
  }
}

/** \brief Adds --tile-cells, --appearance and --neighbourhood to a subcommand. */
inline void
addSpatialDataOptions(CLI::App* command, training::SpatialDataOptions& options)
{
  command->add_option("--tile-cells", options.tile_cells,
                      "Side of the square tiles the grids are cut into, cells (0: whole grids); the folds split whole tiles")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  const std::map<std::string, crf::Appearance> appearances{{"lidar", crf::Appearance::lidar},
                                                           {"mean_rgb", crf::Appearance::mean_rgb}};
  command->add_option("--appearance", options.appearance,
                      "Appearance of Eq. 5.1: lidar (I_mean, I_median, h_max) or mean_rgb (camera cells only, drives with images)")
      ->transform(CLI::CheckedTransformer(appearances))
      ->default_str(crf::appearanceName(options.appearance));
  const std::map<std::string, crf::Neighbourhood> neighbourhoods{{"4", crf::Neighbourhood::four},
                                                                 {"8", crf::Neighbourhood::eight}};
  command->add_option("--neighbourhood", options.neighbourhood, "4 or 8 neighbours per cell")
      ->transform(CLI::CheckedTransformer(neighbourhoods))
      ->default_str(std::to_string(static_cast<int>(options.neighbourhood)));
}

/** \brief The progress printer of loading: one line per failing input, and one per input for the
 * first ten and every hundredth. */
inline training::InputReport
progressPrinter()
{
  return [seen = std::size_t{0}](const std::string& input, int count, const std::string& error) mutable {
    ++seen;
    if (!error.empty())
      std::cerr << "  skipped " << input << ": " << error << "\n";
    else if (count > 0 && (seen <= 10 || seen % 100 == 0))
      std::cout << "  [" << seen << "] " << input << ": " << count << " samples\n" << std::flush;
  };
}

/** \brief Prints what was loaded: samples, features, groups and the count of each class. */
inline void
printSampleSummary(const SampleSet& samples, std::size_t failed)
{
  std::vector<int> counts(samples.schema.class_names.size(), 0);
  for (const int label : samples.labels)
    ++counts[static_cast<std::size_t>(label)];
  std::cout << samples.size() << " samples (" << samples.schema.feature_set << ", " << samples.values.cols()
            << " features) from " << samples.group_names.size() << " groups:";
  for (std::size_t k = 0; k < counts.size(); ++k)
    std::cout << " " << samples.schema.class_names[k] << " " << counts[k];
  std::cout << (failed > 0 ? "; " + std::to_string(failed) + " inputs skipped" : std::string()) << "\n";
}

/** \brief Loads samples with progress and a summary; `failed` counts the inputs skipped. */
inline SampleSet
loadSamplesWithProgress(const std::vector<std::string>& inputs, const training::TrainingDataOptions& options, std::size_t& failed)
{
  failed = 0;
  const training::InputReport print = progressPrinter();
  const SampleSet samples = training::loadTrainingData(inputs, options, [&](const std::string& input, int count, const std::string& error) {
    failed += error.empty() ? 0 : 1;
    print(input, count, error);
  });
  printSampleSummary(samples, failed);
  return samples;
}

/** \brief Loads the CRF's samples with progress and a summary of each set.
 * \throws CLI::ValidationError for --tile-size, a usage error here */
inline training::SpatialSamples
loadSpatialSamplesWithProgress(const std::vector<std::string>& inputs,
                               const training::TrainingDataOptions& data,
                               const training::SpatialDataOptions& options)
{
  if (data.tile_size_m > 0.0f)
    throw CLI::ValidationError("--tile-size", "the CRF needs whole grids; use --tile-cells to cut them into tiles");
  const training::SpatialSamples samples = training::loadSpatialSamples(inputs, data, options, progressPrinter());
  printSampleSummary(samples.lidar, samples.failed);
  if (options.appearance == crf::Appearance::mean_rgb)
    printSampleSummary(samples.rgb, samples.failed);
  return samples;
}

/** \brief The object samples (§6.6) of INPUTS with the data options (classes, config, label map,
 * intensity scale) and B histogram bins, with progress and a summary; `failed` counts the inputs
 * skipped. */
inline ObjectSampleCollector
loadObjectSamplesWithProgress(const std::vector<std::string>& inputs, const TrainingOptions& options, int bins,
                              std::size_t& failed)
{
  training::ObjectDataOptions data;
  data.detector.histogram_bins = bins;
  data.classes = options.data.classes;
  data.config_file = options.data.config_file;
  data.read = options.data.read;
  failed = 0;
  const training::InputReport print = progressPrinter();
  ObjectSampleCollector collector =
      training::loadObjectSamples(inputs, data, [&](const std::string& input, int count, const std::string& error) {
        failed += error.empty() ? 0 : 1;
        print(input, count, error);
      });
  printSampleSummary(collector.samples(), failed);
  std::cout << "Clustering against the true objects: purity " << 100.0 * collector.scores().purity()
            << " %, completeness " << 100.0 * collector.scores().completeness() << " %\n";
  return collector;
}

} // namespace pcl_terrain::apps
