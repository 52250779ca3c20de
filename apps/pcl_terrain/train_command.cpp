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
  bool spatial{false};
  std::string pairwise{"eq_5_2"};
  int spatial_folds{5};
  training::SpatialDataOptions spatial_data;
  bool objects{false};
  int bins{default_object_histogram_bins};
};

/** The model's spatial part: λ and β by cross-validation over tiles of the training grids (§5.4). */
crf::SpatialModel
learnSpatialPart(const TrainCommandOptions& options, const training::SpatialSamples& samples)
{
  const std::vector<crf::CellTile> tiles =
      training::spatialTiles(samples, options.training.data, options.spatial_data, options.spatial_data.tile_cells);
  crf::SpatialModel model;
  model.energy = options.pairwise == "eq_5_1" ? crf::PairwiseEnergy::contrast : crf::PairwiseEnergy::adjacency;
  model.appearance = options.spatial_data.appearance;
  model.neighbourhood = options.spatial_data.neighbourhood;
  crf::SpatialLearningOptions learning;
  learning.folds = options.spatial_folds;
  learning.forest = options.training.forest;
  std::cout << "Choosing lambda and beta of " << options.pairwise << " by " << learning.folds << "-fold cross-validation over "
            << tiles.size() << " tiles\n"
            << std::flush;
  model = crf::learnSpatialModel(tiles, samples.lidar.schema, model, learning);
  std::cout << "  lambda " << model.lambda << ", beta " << model.beta << "\n";
  return model;
}

void
runTrain(TrainCommandOptions& options)
{
  resolveClassMap(options.training);
  resolveFeatureSet(options.training, options.inputs);
  options.training.forest.validate();
  const std::string& features = options.training.data.features;
  if (options.spatial && !features.empty() && features != lidar_feature_set)
    throw CLI::ValidationError("--spatial", "the CRF refines the LiDAR forest: use -f lidar");
  std::size_t failed = 0;
  training::SpatialSamples spatial_samples;
  if (options.spatial)
    spatial_samples = loadSpatialSamplesWithProgress(options.inputs, options.training.data, options.spatial_data);
  if (options.spatial && options.objects)
    throw CLI::ValidationError("--objects", "an object model has no spatial part: drop --spatial");
  const SampleSet samples =
      options.spatial ? spatial_samples.lidar
      : options.objects ? loadObjectSamplesWithProgress(options.inputs, options.training, options.bins, failed).samples()
                        : loadSamplesWithProgress(options.inputs, options.training.data, failed);
  failed += spatial_samples.failed;
  const auto start = std::chrono::steady_clock::now();
  const RandomForestParameters parameters = chosenForestParameters(options.training, samples);
  io::TerrainModel model{RandomForest::train(samples.values, samples.labels, samples.schema, parameters), std::nullopt};
  if (options.spatial)
    model.spatial = learnSpatialPart(options, spatial_samples);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RandomForest& forest = model.forest;
  const auto directory = std::filesystem::path(options.model_file).parent_path();
  if (!directory.empty())
    std::filesystem::create_directories(directory);
  io::writeModel(options.model_file, model);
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
                          {"forest",
                           {{"active_features", parameters.active_feature_count},
                            {"max_depth", parameters.max_depth},
                            {"min_samples", parameters.min_sample_count},
                            {"balanced", parameters.balance_classes},
                            {"tuned", options.training.tune}}},
                          {"nodes", forest.nodes().size()},
                          {"training_seconds", seconds},
                          {"inputs_skipped", failed}};
    if (model.spatial)
      report["spatial"] = {{"energy", options.pairwise},
                           {"appearance", crf::appearanceName(options.spatial_data.appearance)},
                           {"lambda", model.spatial->lambda},
                           {"beta", model.spatial->beta}};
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
  train->add_flag("--spatial", options->spatial,
                  "Also learn the CRF (§5.3): lambda and beta by cross-validation over tiles, adjacency statistics "
                  "from the labels; stored in the model for classify/evaluate --spatial");
  train->add_option("--pairwise", options->pairwise, "With --spatial: the pairwise energy, eq_5_1 or eq_5_2")
      ->capture_default_str()
      ->check(CLI::IsMember({"eq_5_1", "eq_5_2"}));
  train->add_option("--spatial-folds", options->spatial_folds, "With --spatial: folds of the lambda/beta search")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  addSpatialDataOptions(train, options->spatial_data);
  train->add_flag("--objects", options->objects,
                  "An object forest (§6.6): the objects above the ground of drives or labelled clouds, one sample per "
                  "object and frame, classes bench, birch, boxwood, car, roses, stone (or --classes)");
  train->add_option("--bins", options->bins, "With --objects: intensity-histogram bins B (10 + B features, Eq. 6.11)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  train->footer(R"(The model file records the feature set, the feature names and the classes
(docs/classification.md): classify and evaluate refuse data of other features.
A failing input is reported and skipped; the exit code is then 1.

Examples:
  pcl_terrain train out/kitti/*.cells.csv --classes road,sidewalk,parking,terrain,vegetation -o kitti.forest
  pcl_terrain train ../shared/data/semantickitti-00-mini/velodyne/000000.bin -c samples/config/semantickitti.yaml \
      --classes road,sidewalk,parking,terrain,vegetation -o kitti.forest
  pcl_terrain train ../shared/data/deep-pavements/images -o pavements.forest   # the recommended camera set, colour_texture
  pcl_terrain train ../shared/data/deep-pavements/images -f ltp --ltp-threshold 9 -o pavements_ltp.forest
  pcl_terrain train out/campus_drive -c samples/config/fx6_dataset2.yaml --spatial -o campus_crf.forest
  pcl_terrain train out/park_1 --objects --bins 14 -o objects.forest)");
  train->callback([options] { runTrain(*options); });
}

const bool train_registered = registerCommand("train", &setupTrain);

} // namespace
} // namespace pcl_terrain::apps
