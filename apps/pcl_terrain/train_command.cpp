// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain train`: labelled data → a random-forest model file (§2.3, §4.3.4, §4.4).

#include "command.h"
#include "training_options.h"

#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/model_io.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <memory>

namespace pcl_terrain::apps {

namespace {

struct TrainCommandOptions {
  std::vector<std::string> inputs;
  std::string model_file{"model.forest"};
  std::string report_file;
  TrainingOptions training;
};

void
runTrain(TrainCommandOptions& options)
{
  resolveClassMap(options.training);
  options.training.forest.validate();
  std::size_t failed = 0;
  const SampleSet samples = loadSamplesWithProgress(options.inputs, options.training.data, failed);
  const auto start = std::chrono::steady_clock::now();
  const RandomForest forest = RandomForest::train(samples.values, samples.labels, samples.schema, options.training.forest);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto directory = std::filesystem::path(options.model_file).parent_path();
  if (!directory.empty())
    std::filesystem::create_directories(directory);
  io::writeForest(options.model_file, forest);
  std::cout << "Trained " << forest.treeCount() << " trees (" << forest.nodes().size() << " nodes) in " << seconds
            << " s; model: " << options.model_file << "\n";
  if (!options.report_file.empty()) {
    nlohmann::json report{{"command", "train"},
                          {"model", options.model_file},
                          {"feature_set", samples.schema.feature_set},
                          {"classes", samples.schema.class_names},
                          {"samples", samples.size()},
                          {"groups", samples.group_names.size()},
                          {"trees", forest.treeCount()},
                          {"nodes", forest.nodes().size()},
                          {"training_seconds", seconds},
                          {"inputs_skipped", failed}};
    io::writeTextAtomically(options.report_file, report.dump(2) + "\n");
  }
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " inputs failed (listed above); the model was trained on the others");
}

void
setupTrain(CLI::App& app)
{
  auto options = std::make_shared<TrainCommandOptions>();
  CLI::App* train = app.add_subcommand("train", "Labelled cells or images → random-forest model (§2.3)");
  train->add_option("inputs", options->inputs,
                    "Cell tables of `pcl_terrain grid` (.csv), labelled clouds (.pcd/.bin), or folders of class folders of images")
      ->required()
      ->check(CLI::ExistingPath);
  train->add_option("-o,--output", options->model_file, "Model file to write")->capture_default_str();
  addTrainingDataOptions(train, options->training);
  addForestOptions(train, options->training);
  train->add_option("--report", options->report_file, "JSON summary");
  train->footer(R"(The model file records the feature set, the feature names and the classes
(docs/classification.md): classify and evaluate refuse data of other features.
A failing input is reported and skipped; the exit code is then 1.

Examples:
  pcl_terrain train out/kitti/*.cells.csv --classes road,sidewalk,parking,terrain,vegetation -o kitti.forest
  pcl_terrain train ../shared/data/semantickitti-00-mini/velodyne/000000.bin -c samples/config/semantickitti.yaml \
      --classes road,sidewalk,parking,terrain,vegetation -o kitti.forest
  pcl_terrain train ../shared/data/deep-pavements/images -f ltp --ltp-threshold 9 -o pavements_ltp.forest)");
  train->callback([options] { runTrain(*options); });
}

const bool registered = registerCommand(&setupTrain);

} // namespace
} // namespace pcl_terrain::apps
