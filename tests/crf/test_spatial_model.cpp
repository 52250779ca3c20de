// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The spatial part of a model: tiling sample sets, learning λ/β and the adjacency statistics,
// classifying a grid, and storing it in the model file.
#include "error_message.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/spatial_evaluation.h>
#include <pcl_terrain/crf/spatial_model.h>
#include <pcl_terrain/io/model_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::crf;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

ModelSchema
lidarSchema(int classes)
{
  ModelSchema schema{"lidar", {}, {}};
  for (const char* name : {"h_max", "h_sigma", "i_min", "i_max", "i_range", "i_mean", "i_median", "i_sigma", "distance",
                           "incidence_angle", "n_points"})
    schema.feature_names.emplace_back(name);
  for (int k = 0; k < classes; ++k)
    schema.class_names.push_back("class" + std::to_string(k));
  return schema;
}

/** `grids` grids of 6 × 8 cells, left half class 0, right half class 1; the features say the
 * class through i_mean with noise that makes ~15 % of cells look like the other class. */
SampleSet
twoRegionGrids(int grids, std::mt19937& rng)
{
  std::normal_distribution<float> noise(0.0f, 1.0f);
  SampleSet samples;
  samples.schema = lidarSchema(2);
  const int rows = 6, cols = 8;
  samples.values.resize(grids * rows * cols, 11);
  for (int g = 0; g < grids; ++g) {
    samples.group_names.push_back("grid" + std::to_string(g));
    for (int cell = 0; cell < rows * cols; ++cell) {
      const int row = g * rows * cols + cell, truth = cell % cols < cols / 2 ? 0 : 1;
      samples.values.row(row).setConstant(0.0f);
      samples.values(row, 5) = static_cast<float>(truth) + 0.5f * noise(rng); // i_mean
      samples.values(row, 0) = 0.1f * noise(rng);                              // h_max
      samples.labels.push_back(truth);
      samples.groups.push_back(g);
      samples.cells.push_back(cell);
    }
  }
  return samples;
}

TEST(TilesFromSamples, CutsEachGridIntoSquareTilesWithTheLidarAppearance)
{
  std::mt19937 rng{1};
  const SampleSet samples = twoRegionGrids(2, rng);
  const std::vector<CellTile> tiles = tilesFromSamples(samples, 6, 8, 4);
  // 6 × 8 cells in tiles of 4: rows 0–3 / 4–5 × cols 0–3 / 4–7 = 4 tiles per grid.
  ASSERT_EQ(tiles.size(), 8u);
  EXPECT_EQ(tiles[0].graph.size(), 16);
  EXPECT_EQ(tiles[2].graph.size(), 8); // rows 4–5, cols 0–3
  EXPECT_EQ(tiles[0].group, "grid0");
  EXPECT_EQ(tiles[4].group, "grid1");
  // Tile 1 (rows 0–3, cols 4–7) is all class 1; its first variable is grid cell 4.
  EXPECT_EQ(tiles[1].truth, std::vector<int>(16, 1));
  EXPECT_FLOAT_EQ(tiles[1].features(0, 5), samples.values(4, 5));
  EXPECT_DOUBLE_EQ(tiles[1].appearance(0, 0), samples.values(4, 5)); // I_mean
  EXPECT_DOUBLE_EQ(tiles[1].appearance(0, 2), samples.values(4, 0)); // h_max
  // A whole-grid tile has the 8-neighbourhood: an inner cell has 8 neighbours.
  const std::vector<CellTile> whole = tilesFromSamples(samples, 6, 8, 0);
  ASSERT_EQ(whole.size(), 2u);
  EXPECT_EQ(whole[0].graph.degree(whole[0].graph.variableOf(9)), 8);
}

TEST(TilesFromSamples, MeanRgbKeepsTheCellsTheCameraSaw)
{
  std::mt19937 rng{2};
  const SampleSet samples = twoRegionGrids(1, rng);
  SampleSet rgb;
  rgb.schema = ModelSchema{"mean_rgb", {"r", "g", "b"}, samples.schema.class_names};
  rgb.group_names = {"grid0"};
  rgb.values.resize(3, 3);
  for (int i = 0; i < 3; ++i) {
    rgb.values.row(i) << 10.0f * static_cast<float>(i), 1.0f, 2.0f;
    rgb.labels.push_back(0);
    rgb.groups.push_back(0);
    rgb.cells.push_back(i == 2 ? 9 : i); // cells 0, 1 and 9
  }
  const std::vector<CellTile> tiles = tilesFromSamples(samples, 6, 8, 0, Appearance::mean_rgb, &rgb);
  ASSERT_EQ(tiles.size(), 1u);
  EXPECT_EQ(tiles[0].graph.size(), 3);
  EXPECT_EQ(tiles[0].graph.cell(2), 9);
  EXPECT_DOUBLE_EQ(tiles[0].appearance(2, 0), 20.0 / 255.0); // colours scaled to [0, 1]
  EXPECT_NE(errorMessage<InvalidParameter>([&] { tilesFromSamples(samples, 6, 8, 0, Appearance::mean_rgb); })
                .find("needs the mean_rgb samples"),
            npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { tilesFromSamples(samples, 4, 8, 0); }).find("outside the 4 x 8 grid"),
            npos);
}

TEST(SpatialModel, LearnsParametersThatRepairNoisyCellsAndCountsAdjacency)
{
  std::mt19937 rng{3};
  const SampleSet training = twoRegionGrids(10, rng);
  const std::vector<CellTile> tiles = tilesFromSamples(training, 6, 8, 0);
  SpatialLearningOptions options;
  options.folds = 5;
  options.forest.tree_count = 20;
  const SpatialModel model = learnSpatialModel(tiles, lidarSchema(2), SpatialModel{}, options);
  EXPECT_EQ(model.energy, PairwiseEnergy::adjacency);
  EXPECT_GT(model.lambda, 0.0);
  EXPECT_NE(std::find(options.lambdas.begin(), options.lambdas.end(), model.lambda), options.lambdas.end());
  const std::vector<double> betas = defaultBetas(PairwiseEnergy::adjacency);
  EXPECT_NE(std::find(betas.begin(), betas.end(), model.beta), betas.end());
  // Adjacency counted on the true labels: two halves, so same-class neighbours dominate, and the
  // prior is one half each (with the Laplace pseudo-count).
  ASSERT_EQ(model.adjacency.conditional.rows(), 2);
  EXPECT_GT(model.adjacency.conditional(0, 0), 0.7);
  EXPECT_NEAR(model.adjacency.conditional.row(1).sum(), 1.0, 1e-12);
  EXPECT_NEAR(model.adjacency.prior(0), 0.5, 1e-9);

  // On a new grid the CRF corrects cell-wise mistakes: the left half is class 0 with two cells
  // shown as class 1 by the forest.
  const int rows = 6, cols = 8;
  const GridGraph graph(rows, cols, std::vector<bool>(rows * cols, true));
  Eigen::MatrixXd p(rows * cols, 2);
  for (int i = 0; i < rows * cols; ++i) {
    const int truth = i % cols < cols / 2 ? 0 : 1;
    p.row(i) << (truth == 0 ? 0.8 : 0.2), (truth == 0 ? 0.2 : 0.8);
  }
  p.row(9) << 0.4, 0.6;  // row 1, col 1: inside the class-0 half
  p.row(26) << 0.45, 0.55; // row 3, col 2
  const SpatialClassification result = classifySpatially(model, graph, p, Eigen::MatrixXd());
  EXPECT_EQ(result.cellwise[9], 1);
  EXPECT_EQ(result.inference.labels[9], 0);
  EXPECT_EQ(result.inference.labels[26], 0);
  EXPECT_EQ(result.inference.labels[4], 1);
  EXPECT_LE(result.inference.energy, result.inference.initial_energy);
  for (int i = 0; i < rows * cols; ++i)
    EXPECT_NEAR(result.probabilities.row(i).sum(), 1.0, 1e-9);
  EXPECT_GT(result.probabilities(9, 0), 0.5); // Eq. 6.7 follows the repaired label
}

TEST(SpatialModel, BadParametersAreRejected)
{
  SpatialModel model;
  model.adjacency.conditional = Eigen::MatrixXd::Constant(2, 2, 0.5);
  model.adjacency.prior = Eigen::VectorXd::Constant(2, 0.5);
  model.validate(2);
  model.lambda = 0.0;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { model.validate(2); }).find("lambda = 0"), npos);
  model.lambda = 1.0;
  model.annealing.cooling = 1.0;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { model.validate(2); }).find("cooling"), npos);
  model.annealing.cooling = 0.98;
  EXPECT_THROW(model.validate(3), InvalidParameter); // adjacency of 2 classes
  EXPECT_THROW(appearanceFromName("hsv"), InvalidParameter);
}

/** FNV-1a 64 as the model file's checksum. */
std::uint64_t
fnv1a(const std::string& bytes)
{
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

class SpatialModelFile : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    std::mt19937 rng{4};
    const SampleSet samples = twoRegionGrids(2, rng);
    RandomForestParameters parameters;
    parameters.tree_count = 5;
    forest_.emplace(RandomForest::train(samples.values, samples.labels, samples.schema, parameters));
    spatial_.energy = PairwiseEnergy::contrast;
    spatial_.appearance = Appearance::mean_rgb;
    spatial_.neighbourhood = Neighbourhood::four;
    spatial_.lambda = 0.5;
    spatial_.beta = 1.0 / 3.0;
    spatial_.adjacency.conditional.resize(2, 2);
    spatial_.adjacency.conditional << 0.9, 0.1, 0.3, 0.7;
    spatial_.adjacency.prior.resize(2);
    spatial_.adjacency.prior << 0.4, 0.6;
    spatial_.annealing.seed = 7;
    spatial_.annealing.random_order = true;
  }
  std::optional<RandomForest> forest_;
  SpatialModel spatial_;
};

TEST_F(SpatialModelFile, RoundTripKeepsEveryParameterExactly)
{
  const io::TerrainModel loaded = io::modelFromBytes(io::modelToBytes({*forest_, spatial_}), "m.forest");
  ASSERT_TRUE(loaded.spatial.has_value());
  const SpatialModel& s = *loaded.spatial;
  EXPECT_EQ(s.energy, PairwiseEnergy::contrast);
  EXPECT_EQ(s.appearance, Appearance::mean_rgb);
  EXPECT_EQ(s.neighbourhood, Neighbourhood::four);
  EXPECT_EQ(s.lambda, 0.5);
  EXPECT_EQ(s.beta, 1.0 / 3.0);
  EXPECT_EQ(s.adjacency.conditional, spatial_.adjacency.conditional);
  EXPECT_EQ(s.adjacency.prior, spatial_.adjacency.prior);
  EXPECT_EQ(s.annealing.seed, 7u);
  EXPECT_TRUE(s.annealing.random_order);
  EXPECT_EQ(s.annealing.max_iterations, 100);
  EXPECT_EQ(loaded.forest.treeCount(), 5);
  EXPECT_FALSE(io::modelFromBytes(io::forestToBytes(*forest_)).spatial.has_value());
}

TEST_F(SpatialModelFile, VersionOneFilesStillLoad)
{
  // Version 1 had no section count: drop it, set the version, re-checksum.
  std::string bytes = io::forestToBytes(*forest_);
  std::string body = bytes.substr(0, bytes.size() - 8 - 4);
  const std::uint32_t one = 1;
  std::memcpy(body.data() + 8, &one, 4);
  const std::uint64_t sum = fnv1a(body);
  body.append(reinterpret_cast<const char*>(&sum), 8);
  const io::TerrainModel loaded = io::modelFromBytes(body, "old.forest");
  EXPECT_FALSE(loaded.spatial.has_value());
  EXPECT_EQ(loaded.forest.treeCount(), 5);
}

/** The model file `bytes` with `from` replaced by `to` in its spatial section, its length and
 * checksum fixed: damage that only the section's reader can catch. */
std::string
withSpatialText(const std::string& bytes, const std::string& from, const std::string& to)
{
  const std::size_t section = bytes.find("energy:");
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + section - 4, 4);
  std::string yaml = bytes.substr(section, length);
  const std::size_t at = yaml.find(from);
  if (at == std::string::npos)
    return "'" + from + "' not in:\n" + yaml;
  yaml.replace(at, from.size(), to);
  const std::string after = bytes.substr(section + length, bytes.size() - 8 - section - length);
  std::string body = bytes.substr(0, section - 4);
  length = static_cast<std::uint32_t>(yaml.size());
  body.append(reinterpret_cast<const char*>(&length), 4);
  body += yaml + after;
  const std::uint64_t sum = fnv1a(body);
  body.append(reinterpret_cast<const char*>(&sum), 8);
  return body;
}

TEST_F(SpatialModelFile, MistypedMissingOrUnknownKeysNameTheKey)
{
  // yaml-cpp alone said "bad conversion" or "invalid node" (issue 15).
  const std::string bytes = io::modelToBytes({*forest_, spatial_});
  auto message = [&](const std::string& from, const std::string& to) {
    return errorMessage<InvalidInput>([&] { io::modelFromBytes(withSpatialText(bytes, from, to), "m.forest"); });
  };
  EXPECT_EQ(message("lambda: 0.5", "lambda: wide"), "m.forest: spatial section: 'lambda' is not a number");
  EXPECT_EQ(message("energy: eq_5_1", "energie: eq_5_1"),
            "m.forest: spatial section: unknown key 'energie' in the section");
  EXPECT_EQ(message("seed: 7", "seed: 7\n  colour: red"), "m.forest: spatial section: unknown key 'colour' in annealing");
  EXPECT_EQ(message("beta: ", "gamma: "), "m.forest: spatial section: unknown key 'gamma' in the section");
  EXPECT_EQ(message("appearance: mean_rgb\n", ""), "m.forest: spatial section: missing key 'appearance'");
  EXPECT_EQ(message("random_order: true", "random_order: perhaps"),
            "m.forest: spatial section: 'random_order' is not true or false");
}

TEST_F(SpatialModelFile, DuplicateOrEmptyClassNamesAreCorrupt)
{
  ModelSchema schema = forest_->schema();
  schema.class_names[1] = schema.class_names[0];
  const RandomForest twins = RandomForest::fromNodes(forest_->nodes(), forest_->treeOffsets(), schema);
  EXPECT_EQ(errorMessage<InvalidInput>([&] { io::modelFromBytes(io::forestToBytes(twins), "m.forest"); }),
            "m.forest: corrupt model file: classes 0 and 1 are both named '" + schema.class_names[0] + "'");
  schema.class_names[1].clear();
  const RandomForest nameless = RandomForest::fromNodes(forest_->nodes(), forest_->treeOffsets(), schema);
  EXPECT_EQ(errorMessage<InvalidInput>([&] { io::modelFromBytes(io::forestToBytes(nameless), "m.forest"); }),
            "m.forest: corrupt model file: class 1 has an empty name");
}

TEST_F(SpatialModelFile, ACountLargerThanTheFileIsRefusedBeforeAllocating)
{
  // The node count of a valid file raised to 10^9, checksum fixed: 12 GB were it trusted.
  // Without a spatial section the file ends: node count, 12 bytes a node, section count, checksum.
  std::string bytes = io::forestToBytes(*forest_);
  const std::size_t node_count_at = bytes.size() - 8 - 4 - 12 * forest_->nodes().size() - 4;
  std::uint32_t nodes = 0;
  std::memcpy(&nodes, bytes.data() + node_count_at, 4);
  ASSERT_EQ(nodes, forest_->nodes().size());
  const std::uint32_t huge = 1000000000u;
  std::memcpy(bytes.data() + node_count_at, &huge, 4);
  std::string body = bytes.substr(0, bytes.size() - 8);
  const std::uint64_t sum = fnv1a(body);
  body.append(reinterpret_cast<const char*>(&sum), 8);
  const std::string message = errorMessage<InvalidInput>([&] { io::modelFromBytes(body, "m.forest"); });
  EXPECT_NE(message.find("m.forest: corrupt model file: nodes: count 1000000000 needs at least 1.2e+10 bytes but only "),
            npos)
      << message;
}

TEST(EvaluateSpatial, FewerThanTwoTilesIsAnInputErrorNotAFoldRange)
{
  ModelSchema schema;
  schema.feature_names = {"f"};
  schema.class_names = {"a", "b"};
  EXPECT_EQ(errorMessage<InvalidInput>([&] { evaluateSpatial({}, schema); }),
            "[pcl_terrain::crf::evaluateSpatial] 0 tiles; expected at least 2 to cross-validate in 5 folds (more "
            "frames or smaller tiles)");
}

/** How many cells a confusion matrix counted. */
long
countedCells(const ConfusionMatrix& confusion)
{
  return static_cast<long>(confusion.counts().sum());
}

TEST(EvaluateSpatial, TheCrfRepairsTheCellsTheForestGetsWrongOnTwoRegionGrids)
{
  std::mt19937 rng{5};
  const std::vector<CellTile> tiles = tilesFromSamples(twoRegionGrids(10, rng), 6, 8, 0);
  SpatialEvaluationOptions options;
  options.forest.tree_count = 20;
  const SpatialEvaluation result = evaluateSpatial(tiles, lidarSchema(2), options);
  // Every row of the table counts the same 480 cells.
  for (const ConfusionMatrix* confusion :
       {&result.cellwise, &result.contrast, &result.adjacency, &result.mrf_cellwise, &result.mrf})
    EXPECT_EQ(countedCells(*confusion), 480);
  // i_mean = truth + 0.5 N(0, 1): the best cell-wise rule (threshold 0.5) is wrong with
  // probability P(N > 1) = 15.9 %, so a cell-wise rate near 84 %.
  EXPECT_NEAR(result.cellwise.classificationRate(), 0.841, 0.07);
  EXPECT_NEAR(result.mrf_cellwise.classificationRate(), 0.841, 0.07);
  // Two halves of one class each: neighbours outvote isolated mistakes (the chosen λ, β trade
  // them against the cells along the border between the halves).
  EXPECT_GT(result.adjacency.classificationRate(), result.cellwise.classificationRate() + 0.04);
  EXPECT_GT(result.contrast.classificationRate(), result.cellwise.classificationRate() + 0.03);
  EXPECT_GT(result.mrf.classificationRate(), result.mrf_cellwise.classificationRate() + 0.05);
  EXPECT_NE(std::find(options.potts_betas.begin(), options.potts_betas.end(), result.potts_beta), options.potts_betas.end());
}

TEST(TestSpatialModel, CountsTheForestAndTheCrfOnTheSameTestCells)
{
  std::mt19937 rng{7};
  const SampleSet training = twoRegionGrids(10, rng);
  const SampleSet test_samples = twoRegionGrids(4, rng);
  SpatialLearningOptions options;
  options.forest.tree_count = 20;
  const SpatialModel model = learnSpatialModel(tilesFromSamples(training, 6, 8, 0), lidarSchema(2), SpatialModel{}, options);
  const RandomForest forest = RandomForest::train(training.values, training.labels, lidarSchema(2), options.forest);
  const std::vector<CellTile> grids = tilesFromSamples(test_samples, 6, 8, 0);
  const SpatialModelTest test = testSpatialModel(model, forest, grids);
  // The cell-wise row is the forest's own prediction of the test cells.
  ConfusionMatrix forest_alone(2);
  forest_alone.add(test_samples.labels, forest.predict(test_samples.values));
  EXPECT_EQ(test.cellwise.counts(), forest_alone.counts());
  EXPECT_EQ(countedCells(test.spatial), 4 * 48);
  // The spatial row counts the model's CRF labels of each grid against that grid's own truth.
  ConfusionMatrix crf_labels(2);
  for (std::size_t g = 0; g < grids.size(); ++g) {
    std::vector<int> truth(test_samples.labels.begin() + static_cast<long>(g * 48),
                           test_samples.labels.begin() + static_cast<long>((g + 1) * 48));
    crf_labels.add(truth, classifySpatially(model, grids[g].graph, forest.probabilities(grids[g].features).cast<double>(),
                                            grids[g].appearance)
                              .inference.labels);
  }
  EXPECT_EQ(test.spatial.counts(), crf_labels.counts());

  CellTile short_truth = grids[0];
  short_truth.truth.pop_back();
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { testSpatialModel(model, forest, {short_truth}); }),
            "[pcl_terrain::crf::testSpatialModel] grid 'grid0': 48 feature rows and 47 true labels for 48 variables; "
            "expected one each");
}

TEST_F(SpatialModelFile, AnInvalidSpatialSectionIsAClearError)
{
  spatial_.adjacency.prior << 0.4, 0.7; // does not sum to 1
  const std::string bytes = io::modelToBytes({*forest_, spatial_});
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::modelFromBytes(bytes, "m.forest"); }).find("m.forest: invalid spatial section"),
            npos);
}

} // namespace
