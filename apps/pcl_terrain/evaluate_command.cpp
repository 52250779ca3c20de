// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain evaluate`: k-fold cross-validation over whole grids or images, or a trained model on
// a separate test set (§4.6).

#include "command.h"
#include "confusion_report.h"
#include "input_files.h"
#include "training_options.h"

#include <pcl_terrain/classification/baseline_classifiers.h>
#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/crf/spatial_evaluation.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/model_io.h>
#include <pcl_terrain/objects/object_classifier.h>
#include <pcl_terrain/visualization/confusion_image.h>
#include <pcl_terrain/visualization/grid_image.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct EvaluateOptions {
  std::vector<std::string> inputs;
  std::string model_file;
  std::vector<std::string> test_inputs;
  int folds{5};
  unsigned seed{42};
  std::string classifier{"forest"};
  std::string output_dir;
  std::string report_file;
  std::string title;
  std::string fusion;
  float fusion_k{0.5f};
  std::string image_features{"ltp"};
  bool spatial{false};
  training::SpatialDataOptions spatial_data;
  std::string markdown_file;
  TrainingOptions training;
  bool objects{false};
  int bins{default_object_histogram_bins};
};

std::string
parameterText(double lambda, double beta)
{
  std::ostringstream text;
  text << "lambda " << lambda << ", beta " << beta;
  return text.str();
}

std::string
betaText(double beta)
{
  std::ostringstream text;
  text << "beta " << beta;
  return text.str();
}

/** Writes OUTPUT/`markdown_name` and OUTPUT/confusion.png when -o is given, then the report. */
void
writeEvaluationOutputs(const EvaluateOptions& options, const std::string& markdown_name, const std::string& markdown,
                       const ConfusionMatrix& confusion, const std::vector<std::string>& classes,
                       const std::string& title, nlohmann::json& report)
{
  if (!options.output_dir.empty()) {
    createOutputDirectory(options.output_dir);
    const std::string md_path = (fs::path(options.output_dir) / markdown_name).string();
    const std::string png_path = (fs::path(options.output_dir) / "confusion.png").string();
    io::writeTextAtomically(md_path, markdown);
    grid_image::writePng(png_path, confusionImage(confusion, classes, title));
    report["outputs"] = {{"markdown", md_path}, {"png", png_path}};
    std::cout << "Wrote " << md_path << " and " << png_path << "\n";
  }
  if (!options.report_file.empty())
    io::writeTextAtomically(options.report_file, report.dump(2) + "\n");
}

/** Prints the table and writes it (--markdown, OUTPUT/spatial.md) with the CRF's confusion PNG and the report. */
void
writeSpatialOutputs(const EvaluateOptions& options, const std::string& table, const ConfusionMatrix& crf,
                    const std::vector<std::string>& classes, nlohmann::json& report)
{
  std::cout << "\n" << table;
  if (!options.markdown_file.empty())
    io::writeTextAtomically(options.markdown_file, table);
  writeEvaluationOutputs(options, "spatial.md", table, crf, classes, options.title.empty() ? "CRF" : options.title, report);
}

/** `--spatial` over INPUTS: cross-validated cell-wise vs CRF (Eq. 5.1, 5.2) vs MRF on the same cells. */
void
runSpatialCrossValidation(const EvaluateOptions& options)
{
  const training::SpatialSamples samples = loadSpatialSamplesWithProgress(options.inputs, options.training.data, options.spatial_data);
  const std::vector<crf::CellTile> tiles =
      training::spatialTiles(samples, options.training.data, options.spatial_data, options.spatial_data.tile_cells);
  const std::vector<std::string>& classes = samples.lidar.schema.class_names;
  std::size_t cells = 0;
  for (const auto& tile : tiles)
    cells += static_cast<std::size_t>(tile.graph.size());
  const int side = options.spatial_data.tile_cells;
  std::cout << "Cross-validating over " << tiles.size()
            << (side > 0 ? " tiles of " + std::to_string(side) + " x " + std::to_string(side) + " cells" : std::string(" grids"))
            << " (" << cells << " cells, appearance " << crf::appearanceName(options.spatial_data.appearance) << ", " << options.folds << " folds)\n"
            << std::flush;

  crf::SpatialEvaluationOptions evaluation;
  evaluation.folds = options.folds;
  evaluation.forest = options.training.forest;
  evaluation.annealing.seed = static_cast<std::uint32_t>(options.seed);
  const crf::SpatialEvaluation result = crf::evaluateSpatial(tiles, samples.lidar.schema, evaluation);
  const std::string table = ratesMarkdown(
      {{"Cell-wise classification (random forest)", &result.cellwise},
       {"CRF with Eq. 5.1 (" + parameterText(result.contrast_search.lambda, result.contrast_search.beta) + ")", &result.contrast},
       {"CRF with Eq. 5.2 (" + parameterText(result.adjacency_search.lambda, result.adjacency_search.beta) + ")", &result.adjacency},
       {"MRF cell-wise (per-class Gaussians, Eq. 2.44)", &result.mrf_cellwise},
       {"MRF (Eq. 2.44 + 2.49, " + betaText(result.potts_beta) + ")", &result.mrf}},
      classes);
  nlohmann::json report{
      {"command", "evaluate"},
      {"mode", "spatial_cross_validation"},
      {"inputs", options.inputs},
      {"tiles", tiles.size()},
      {"cells", cells},
      {"folds", options.folds},
      {"appearance", crf::appearanceName(options.spatial_data.appearance)},
      {"classes", classes},
      {"cellwise_classification_rate", result.cellwise.classificationRate()},
      {"classification_rate", result.adjacency.classificationRate()},
      {"cellwise", confusionReport(result.cellwise, classes)},
      {"crf_eq_5_1", confusionReport(result.contrast, classes)},
      {"crf_eq_5_2", confusionReport(result.adjacency, classes)},
      {"mrf_cellwise", confusionReport(result.mrf_cellwise, classes)},
      {"mrf", confusionReport(result.mrf, classes)},
      {"parameters",
       {{"eq_5_1", {{"lambda", result.contrast_search.lambda}, {"beta", result.contrast_search.beta}}},
        {"eq_5_2", {{"lambda", result.adjacency_search.lambda}, {"beta", result.adjacency_search.beta}}},
        {"mrf", {{"beta", result.potts_beta}}}}},
      {"inputs_skipped", samples.failed}};
  writeSpatialOutputs(options, table, result.adjacency, classes, report);
  if (samples.failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, samples.failed << " inputs failed (listed above); the evaluation used the others");
}

/** `--spatial --model M --test DATA`: the model's forest and CRF on whole test grids. */
void
runSpatialModelTest(const EvaluateOptions& options)
{
  const io::TerrainModel model = io::readModel(options.model_file);
  if (!model.spatial)
    PCL_TERRAIN_THROW(InvalidInput, options.model_file << ": the model has no spatial part; train it with `pcl_terrain train --spatial`");
  training::TrainingDataOptions data = options.training.data;
  data.classes = model.forest.schema().class_names;
  training::SpatialDataOptions spatial_data = options.spatial_data;
  spatial_data.appearance = model.spatial->appearance;
  spatial_data.neighbourhood = model.spatial->neighbourhood;
  const training::SpatialSamples samples = loadSpatialSamplesWithProgress(options.test_inputs, data, spatial_data);
  model.forest.requireFeatures(samples.lidar.schema.feature_set, samples.lidar.schema.feature_names);
  const std::vector<crf::CellTile> grids = training::spatialTiles(samples, data, spatial_data, 0);
  const std::vector<std::string>& classes = model.forest.schema().class_names;
  const crf::SpatialModelTest test = crf::testSpatialModel(*model.spatial, model.forest, grids);
  const ConfusionMatrix &cellwise = test.cellwise, &spatial = test.spatial;
  const std::string energy = model.spatial->energy == crf::PairwiseEnergy::contrast ? "Eq. 5.1" : "Eq. 5.2";
  const std::string table =
      ratesMarkdown({{"Cell-wise classification (random forest)", &cellwise},
                  {"CRF with " + energy + " (" + parameterText(model.spatial->lambda, model.spatial->beta) + ")", &spatial}},
                 classes);
  nlohmann::json report{{"command", "evaluate"},
                        {"mode", "spatial_model"},
                        {"model", options.model_file},
                        {"test", options.test_inputs},
                        {"grids", grids.size()},
                        {"classes", classes},
                        {"energy", energy},
                        {"lambda", model.spatial->lambda},
                        {"beta", model.spatial->beta},
                        {"cellwise_classification_rate", cellwise.classificationRate()},
                        {"classification_rate", spatial.classificationRate()},
                        {"cellwise", confusionReport(cellwise, classes)},
                        {"crf", confusionReport(spatial, classes)},
                        {"inputs_skipped", samples.failed}};
  writeSpatialOutputs(options, table, spatial, classes, report);
  if (samples.failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, samples.failed << " inputs failed (listed above); the evaluation used the others");
}

/** `--fusion`: LiDAR and camera forests per fold and their fusion on the camera's cells (§4.5). */
void
runFusion(EvaluateOptions& options)
{
  training::TrainingDataOptions lidar_options = options.training.data, image_options = options.training.data;
  lidar_options.features = lidar_feature_set;
  lidar_options.tile_size_m = image_options.tile_size_m = 0.0f; // cells are matched per grid
  image_options.features = options.image_features;
  std::size_t failed_lidar = 0, failed_image = 0;
  SampleSet lidar = loadSamplesWithProgress(options.inputs, lidar_options, failed_lidar);
  SampleSet image = loadSamplesWithProgress(options.inputs, image_options, failed_image);
  const std::vector<std::string> classes = classUnion(lidar.schema.class_names, image.schema.class_names);
  relabelSamples(lidar, classes);
  relabelSamples(image, classes);
  const bool weighted = options.fusion == "weighted";
  const FusionEvaluation result = crossValidateFusion(lidar, image, options.folds, options.training.forest, weighted,
                                                      options.fusion_k, static_cast<std::uint32_t>(options.seed));
  const std::string method = weighted ? "weighted sum, k = " + std::to_string(options.fusion_k) : std::string("normalized maximum");
  std::cout << "\n" << options.folds << "-fold cross-validation over grids; " << result.cells << " camera cells ("
            << result.cells_with_lidar << " also classified by the LiDAR)\n\nCamera only (" << image.schema.feature_set
            << "):\n\n"
            << confusionMarkdown(result.image_only, classes) << "\nLiDAR only (1/K where it has no cell):\n\n"
            << confusionMarkdown(result.lidar_only, classes) << "\nFused (" << method << "):\n\n"
            << confusionMarkdown(result.fused, classes);
  const auto entry = [&](const ConfusionMatrix& m) { return confusionReport(m, classes); };
  nlohmann::json report{{"command", "evaluate"}, {"mode", "fusion"}, {"method", method}, {"classes", classes},
                        {"cells", result.cells}, {"cells_with_lidar", result.cells_with_lidar},
                        {"image_features", image.schema.feature_set},
                        {"classification_rate", entry(result.fused)["classification_rate"]},
                        {"image_only", entry(result.image_only)}, {"lidar_only", entry(result.lidar_only)},
                        {"fused", entry(result.fused)}};
  if (!options.report_file.empty())
    io::writeTextAtomically(options.report_file, report.dump(2) + "\n");
  if (failed_lidar + failed_image > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed_lidar + failed_image << " inputs failed (listed above); the evaluation used the others");
}

/** `--objects`: k-fold cross-validation over whole true objects, or a model on test data, with the
 * clustering's purity and completeness against the true objects (§6.6). */
void
runObjects(const EvaluateOptions& options, bool with_model)
{
  std::size_t failed = 0;
  std::optional<RandomForest> forest;
  TrainingOptions training = options.training;
  int bins = options.bins;
  if (with_model) {
    forest = io::readForest(options.model_file);
    training.data.classes = forest->schema().class_names;
    bins = objectHistogramBinsOf(forest->schema(), options.model_file);
  }
  const ObjectSampleCollector collector =
      loadObjectSamplesWithProgress(with_model ? options.test_inputs : options.inputs, training, bins, failed);
  const SampleSet& samples = collector.samples();
  const std::vector<std::string>& class_names = samples.schema.class_names;
  ConfusionMatrix confusion(static_cast<int>(class_names.size()));
  std::string description;
  if (with_model) {
    forest->requireFeatures(samples.schema.feature_set, samples.schema.feature_names);
    confusion.add(samples.labels, forest->predict(samples.values));
    description = "object model " + options.model_file + " (" + std::to_string(forest->treeCount()) + " trees, " +
                  samples.schema.feature_set + ") on a separate test set";
  }
  else {
    const TrainPredict train_predict = options.classifier == "forest"
                                           ? forestTrainPredict(options.training.forest)
                                           : baselineTrainPredict(baselineClassifier(options.classifier));
    confusion = crossValidate(samples, options.folds, train_predict, static_cast<std::uint32_t>(options.seed));
    description = std::to_string(options.folds) + "-fold cross-validation over " +
                  std::to_string(samples.group_names.size()) + " objects, " + options.classifier +
                  (options.classifier == "forest" ? " (" + std::to_string(options.training.forest.tree_count) + " trees)"
                                                  : "") +
                  ", " + samples.schema.feature_set;
  }
  const std::string markdown = confusionMarkdown(confusion, class_names);
  std::cout << "\n" << description << "\n\n" << markdown;
  const ClusteringScores& scores = collector.scores();
  nlohmann::json report{{"command", "evaluate"},
                        {"mode", with_model ? "objects_model" : "objects_cross_validation"},
                        {"description", description},
                        {"classes", class_names},
                        {"samples", samples.size()},
                        {"objects", samples.group_names.size()},
                        {"purity", scores.purity()},
                        {"completeness", scores.completeness()},
                        {"inputs_skipped", failed}};
  report.update(confusionReport(confusion, class_names));
  const std::string title = options.title.empty() ? description : options.title;
  writeEvaluationOutputs(options, "confusion.md", "# " + title + "\n\n" + markdown, confusion, class_names, title, report);
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " inputs failed (listed above); the evaluation used the others");
}

void
runEvaluate(EvaluateOptions& options)
{
  resolveClassMap(options.training);
  resolveFeatureSet(options.training, options.inputs);
  options.training.forest.validate();
  if (!options.fusion.empty()) {
    if (options.inputs.empty())
      throw CLI::ValidationError("--fusion", "needs INPUTS (labelled drives with camera)");
    runFusion(options);
    return;
  }
  const bool with_model = !options.model_file.empty();
  if (with_model == !options.inputs.empty())
    throw CLI::ValidationError("evaluate", "give either INPUTS (cross-validation) or --model M --test DATA");
  if (with_model && options.test_inputs.empty())
    throw CLI::ValidationError("--model", "needs --test DATA");
  if (options.objects) {
    runObjects(options, with_model);
    return;
  }
  if (options.spatial) {
    if (with_model)
      runSpatialModelTest(options);
    else
      runSpatialCrossValidation(options);
    return;
  }

  std::size_t failed = 0;
  std::vector<std::string> class_names;
  std::string description;
  std::unique_ptr<ConfusionMatrix> confusion;
  const auto start = std::chrono::steady_clock::now();
  if (with_model) {
    const RandomForest forest = io::readForest(options.model_file);
    training::TrainingDataOptions data = options.training.data;
    // The test data are described by the model's feature set: "lidar", "ltp k=9", "tsurf sigma=30".
    const std::string& set = forest.schema().feature_set;
    data.features = isLidarFeatureSet(set) ? set : featureSetKind(set);
    if (!isLidarFeatureSet(set))
      data.image = imageFeatureSetParameters(set, options.model_file);
    data.classes = forest.schema().class_names;
    const SampleSet test = loadSamplesWithProgress(options.test_inputs, data, failed);
    forest.requireFeatures(test.schema.feature_set, test.schema.feature_names);
    class_names = forest.schema().class_names;
    confusion = std::make_unique<ConfusionMatrix>(static_cast<int>(class_names.size()));
    confusion->add(test.labels, forest.predict(test.values));
    description = "model " + options.model_file + " (" + std::to_string(forest.treeCount()) + " trees, " + set +
                  ") on a separate test set";
  }
  else {
    const SampleSet samples = loadSamplesWithProgress(options.inputs, options.training.data, failed);
    class_names = samples.schema.class_names;
    const TrainPredict train_predict = options.classifier != "forest" ? baselineTrainPredict(baselineClassifier(options.classifier))
                                       : options.training.tune        ? tunedForestTrainPredict(options.training.forest)
                                                                      : forestTrainPredict(options.training.forest);
    confusion = std::make_unique<ConfusionMatrix>(
        crossValidate(samples, options.folds, train_predict, static_cast<std::uint32_t>(options.seed)));
    description = std::to_string(options.folds) + "-fold cross-validation over " +
                  std::to_string(samples.group_names.size()) + " groups, " + options.classifier +
                  (options.classifier == "forest" ? " (" + std::to_string(options.training.forest.tree_count) + " trees" +
                                                        (options.training.forest.balance_classes ? ", balanced" : "") +
                                                        (options.training.tune ? ", tuned per fold" : "") + ")"
                                                  : "") +
                  ", " + samples.schema.feature_set;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string markdown = confusionMarkdown(*confusion, class_names);
  std::cout << "\n" << description << "\n\n" << markdown;

  const std::string title = options.title.empty() ? description : options.title;
  nlohmann::json report{{"command", "evaluate"},
                        {"mode", with_model ? "model" : "cross_validation"},
                        {"description", description},
                        {"classes", class_names},
                        {"seconds", seconds},
                        {"inputs_skipped", failed}};
  report.update(confusionReport(*confusion, class_names));
  writeEvaluationOutputs(options, "confusion.md", "# " + title + "\n\n" + markdown, *confusion, class_names, title, report);
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " inputs failed (listed above); the evaluation used the others");
}

void
setupEvaluate(CLI::App& app)
{
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* evaluate = app.add_subcommand(
      "evaluate", "Cross-validation over whole grids/images, or a model on a test set: classification rate (§4.6)");
  evaluate->add_option("inputs", options->inputs, "Data for cross-validation (kinds as for `train`)")
      ->check(CLI::ExistingPath);
  evaluate->add_option("--model", options->model_file, "Evaluate this trained model instead (needs --test)")
      ->check(CLI::ExistingFile);
  evaluate->add_option("--test", options->test_inputs, "Test data for --model (kinds as for `train`)")
      ->check(CLI::ExistingPath);
  evaluate->add_option("-k,--folds", options->folds, "Number of folds")->capture_default_str()->check(CLI::Range(2, 1000));
  evaluate->add_option("--seed", options->seed, "Seed of the fold assignment")->capture_default_str();
  evaluate->add_option("--classifier", options->classifier, "forest, or one of OpenCV's mlp, logistic, svm, tree (Tab. 4.3)")
      ->capture_default_str()
      ->check(CLI::IsMember({"forest", "mlp", "logistic", "svm", "tree"}));
  addTrainingDataOptions(evaluate, options->training);
  addForestOptions(evaluate, options->training);
  evaluate->add_option("-o,--output", options->output_dir, "Write confusion.md and confusion.png here");
  evaluate->add_option("--report", options->report_file,
                       "JSON with classification_rate, per_class_rates and confusion_matrix");
  evaluate->add_option("--title", options->title, "Title of the confusion matrix outputs");
  evaluate->add_option("--fusion", options->fusion,
                       "Cross-validate LiDAR-camera fusion on labelled drives: weighted (Eq. 4.11) or max (Eq. 4.12)")
      ->check(CLI::IsMember({"weighted", "max"}));
  evaluate->add_option("--fusion-k", options->fusion_k, "Camera weight k of the weighted sum")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 1.0f));
  evaluate->add_option("--image-features", options->image_features, "Camera features for --fusion")
      ->capture_default_str()
      ->check(CLI::IsMember({"lbp", "ltp", "tsurf"}));
  evaluate->add_flag("--spatial", options->spatial,
                     "Spatial classification (§5.3): cell-wise vs CRF Eq. 5.1 / 5.2 vs MRF on the same cells, or with "
                     "--model the model's CRF (train --spatial)");
  addSpatialDataOptions(evaluate, options->spatial_data);
  evaluate->add_option("--markdown", options->markdown_file, "With --spatial: the results table as Markdown");
  evaluate->add_flag("--objects", options->objects,
                     "Object classification (§6.6): folds split whole true objects; the report adds the clustering's "
                     "purity and completeness against the true objects");
  evaluate->add_option("--bins", options->bins, "With --objects: intensity-histogram bins B (Eq. 6.11)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  evaluate->footer(R"(Folds split whole groups — grids (one per cell table or cloud), images, or with
--tile-size spatial tiles — never the cells of one grid (§4.6). The classification rate is the
mean per-class true-positive rate.

Examples:
  pcl_terrain evaluate ../shared/data/deep-pavements/images -f ltp -k 5 -o out/eval_ltp --report out/ltp.json
  pcl_terrain evaluate out/kitti/*.cells.csv --tile-size 10 --classes road,sidewalk,parking,terrain,vegetation
  pcl_terrain evaluate --model kitti.forest --test out/kitti_test/*.cells.csv --report test.json
  pcl_terrain evaluate samples/drives/campus_default --fusion weighted --fusion-k 0.5 -k 4 --report fusion.json
  pcl_terrain evaluate ../shared/data/semantickitti-00-mini/velodyne/00000{0,1}.bin -c samples/config/semantickitti.yaml \
      --classes road,sidewalk,parking,terrain,vegetation --spatial --report spatial_kitti.json --markdown spatial_kitti.md
  pcl_terrain evaluate --spatial --model campus_crf.forest --test out/drive_test -c samples/config/fx6_dataset2.yaml
  pcl_terrain evaluate out/park_1 out/park_2 --objects --bins 14 -k 10 --report objects.json

With --spatial, the JSON report holds classification_rate after the CRF (Eq. 5.2, or the model's
energy) and cellwise_classification_rate before it, on the same cells; --tile-cells cuts each grid
into square tiles, the units of the folds.)");
  evaluate->callback([options] { runEvaluate(*options); });
}

const bool evaluate_registered = registerCommand("evaluate", &setupEvaluate);

} // namespace
} // namespace pcl_terrain::apps
