// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The data and forest options shared by `pcl_terrain train` and `pcl_terrain evaluate`.

#include "input_files.h"

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/object_training_data.h>
#include <pcl_terrain/io/training_data.h>

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/** \brief Options that say which samples to load and how to train a forest. */
struct TrainingOptions {
  io::TrainingDataOptions data;
  std::vector<std::string> class_map; // raw=class
  RandomForestParameters forest;
};

/** \brief Adds the data options (feature set, classes, label map…) to a subcommand. */
inline void
addTrainingDataOptions(CLI::App* command, TrainingOptions& options)
{
  command->add_option("-f,--features", options.data.features, "Feature set: lidar, lbp, ltp, tsurf or mean_rgb")
      ->capture_default_str()
      ->check(CLI::IsMember({"lidar", "lbp", "ltp", "tsurf", "mean_rgb"}));
  command->add_option("--ltp-threshold", options.data.image.ltp_threshold, "LTP threshold k (Eq. 2.5)")
      ->capture_default_str()
      ->check(CLI::Range(0, 255));
  command->add_option("--tsurf-scale", options.data.image.tsurf_scale, "TSURF scale sigma, pixels (window 20 sigma)")
      ->capture_default_str()
      ->check(CLI::Range(0.5f, 1000.0f));
  command->add_flag("--tsurf-isolated", options.data.image.tsurf_isolated,
                    "TSURF of the cell patch alone: pixels outside the cell count as its mean grey (Tab. 4.4)");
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

/** \brief Progress lines for the loaders: the first ten inputs and every 100th, and every failure
 * on stderr (counted in failed). */
inline io::InputReport
progressReport(std::size_t& seen, std::size_t& failed)
{
  return [&seen, &failed](const std::string& input, int count, const std::string& error) {
    ++seen;
    if (!error.empty()) {
      std::cerr << "  skipped " << input << ": " << error << "\n";
      ++failed;
    }
    else if (count > 0 && (seen <= 10 || seen % 100 == 0)) {
      std::cout << "  [" << seen << "] " << input << ": " << count << " samples\n" << std::flush;
    }
  };
}

/** \brief Prints the number of samples per class. */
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

/** \brief Loads samples with progress (progressReport()) and their summary. */
inline SampleSet
loadSamplesWithProgress(const std::vector<std::string>& inputs, const io::TrainingDataOptions& options, std::size_t& failed)
{
  std::size_t seen = 0;
  failed = 0;
  const SampleSet samples = io::loadTrainingData(inputs, options, progressReport(seen, failed));
  printSampleSummary(samples, failed);
  return samples;
}

/** \brief The object samples (§6.6) of INPUTS with the data options (classes, config, label map,
 * intensity scale) and B histogram bins, with the same progress lines; failed counts skipped inputs. */
inline ObjectSampleCollector
loadObjectSamplesWithProgress(const std::vector<std::string>& inputs, const TrainingOptions& options, int bins,
                              std::size_t& failed)
{
  io::ObjectDataOptions data;
  data.detector.histogram_bins = bins;
  data.classes = options.data.classes;
  data.config_file = options.data.config_file;
  data.read = options.data.read;
  std::size_t seen = 0;
  failed = 0;
  ObjectSampleCollector collector = io::loadObjectSamples(inputs, data, progressReport(seen, failed));
  printSampleSummary(collector.samples(), failed);
  std::cout << "Clustering against the true objects: purity " << 100.0 * collector.scores().purity()
            << " %, completeness " << 100.0 * collector.scores().completeness() << " %\n";
  return collector;
}

} // namespace pcl_terrain::apps
