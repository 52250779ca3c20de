// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <scratch_directory.h>

#include <pcl_terrain/classification/opencv_forest.h>
#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/io/model_io.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <sys/resource.h>

namespace {

using pcl_terrain::FeatureMatrix;
using pcl_terrain::InvalidInput;
using pcl_terrain::ModelSchema;
using pcl_terrain::RandomForest;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

ModelSchema
schemaFor(int features, int classes)
{
  ModelSchema schema;
  schema.feature_set = "test";
  for (int j = 0; j < features; ++j)
    schema.feature_names.push_back("f" + std::to_string(j));
  for (int k = 0; k < classes; ++k)
    schema.class_names.push_back("c" + std::to_string(k));
  return schema;
}

/** Noisy classes: class k has its mean at k along every feature, σ = 0.8, so they overlap. */
void
noisyClasses(int n, int features, int classes, std::uint32_t seed, FeatureMatrix& x, std::vector<int>& y)
{
  std::mt19937 rng{seed};
  std::normal_distribution<float> noise(0.0f, 0.8f);
  x.resize(n, features);
  y.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    y[static_cast<std::size_t>(i)] = i % classes;
    for (int j = 0; j < features; ++j)
      x(i, j) = static_cast<float>((i % classes) * (j % 3 == 0 ? 1 : -1)) + noise(rng);
  }
}

TEST(RandomForest, SeparatesAThresholdExactly)
{
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  FeatureMatrix x(400, 3);
  std::vector<int> y(400);
  for (int i = 0; i < 400; ++i) {
    x.row(i) << u(rng), u(rng), u(rng);
    y[static_cast<std::size_t>(i)] = x(i, 1) >= 0.5f ? 1 : 0; // only feature 1 matters
  }
  const auto forest = RandomForest::train(x, y, schemaFor(3, 2));
  EXPECT_EQ(forest.treeCount(), 100);
  FeatureMatrix test(4, 3);
  test << 0.5f, 0.1f, 0.9f, 0.2f, 0.9f, 0.1f, 0.9f, 0.02f, 0.5f, 0.1f, 0.97f, 0.5f;
  const FeatureMatrix p = forest.probabilities(test);
  EXPECT_FLOAT_EQ(p(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(p(1, 1), 1.0f);
  EXPECT_FLOAT_EQ(p(2, 0), 1.0f);
  EXPECT_FLOAT_EQ(p(3, 1), 1.0f);
  EXPECT_EQ(forest.predict(test), (std::vector<int>{0, 1, 0, 1}));
}

TEST(RandomForest, LearnsXorThatNoSingleSplitSeparates)
{
  std::mt19937 rng{7};
  std::normal_distribution<float> noise(0.0f, 0.1f);
  FeatureMatrix x(800, 2);
  std::vector<int> y(800);
  for (int i = 0; i < 800; ++i) {
    const int a = i % 2, b = (i / 2) % 2;
    x.row(i) << static_cast<float>(a) + noise(rng), static_cast<float>(b) + noise(rng);
    y[static_cast<std::size_t>(i)] = a ^ b;
  }
  const auto forest = RandomForest::train(x, y, schemaFor(2, 2));
  FeatureMatrix test(4, 2);
  test << 0, 0, 1, 0, 0, 1, 1, 1;
  EXPECT_EQ(forest.predict(test), (std::vector<int>{0, 1, 1, 0}));
}

TEST(RandomForest, ProbabilitiesAreVoteFractionsSummingToOne)
{
  FeatureMatrix x, test;
  std::vector<int> y, unused;
  noisyClasses(600, 11, 5, 1, x, y);
  noisyClasses(300, 11, 5, 2, test, unused);
  pcl_terrain::RandomForestParameters parameters;
  parameters.tree_count = 10;
  const auto forest = RandomForest::train(x, y, schemaFor(11, 5), parameters);
  const FeatureMatrix p = forest.probabilities(test);
  const Eigen::MatrixXi votes = forest.votes(test);
  for (Eigen::Index i = 0; i < test.rows(); ++i) {
    EXPECT_NEAR(p.row(i).sum(), 1.0f, 1e-6f);
    EXPECT_EQ(votes.row(i).sum(), 10);
    for (int k = 0; k < 5; ++k)
      EXPECT_FLOAT_EQ(p(i, k), static_cast<float>(votes(i, k)) / 10.0f);
  }
}

/** The address space this process already uses, from /proc/self/status (VmSize, kB). */
std::uint64_t
addressSpaceBytes()
{
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmSize:", 0) == 0)
      return std::stoull(line.substr(7)) * 1024;
  return 0;
}

/** In a death test's child: trains at the default depth with 1 GB of address space to spare and
 * exits 3 after printing the InvalidParameter's message, 0 if training succeeded. */
[[noreturn]] void
trainWithLittleAddressSpace(const FeatureMatrix& x, const std::vector<int>& y, const pcl_terrain::ModelSchema& schema)
{
  const rlim_t bytes = addressSpaceBytes() + (rlim_t{1} << 30);
  const rlimit limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &limit);
  try {
    RandomForest::train(x, y, schema, pcl_terrain::RandomForestParameters{});
  }
  catch (const pcl_terrain::InvalidParameter& e) {
    std::fprintf(stderr, "%s\n", e.message().c_str());
    std::_Exit(3);
  }
  std::_Exit(0);
}

// AddressSanitizer's operator new reports an out-of-memory and aborts instead of throwing
// std::bad_alloc (allocator_may_return_null covers malloc only), so there is nothing to catch.
#if defined(__SANITIZE_ADDRESS__)
#define PCL_TERRAIN_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PCL_TERRAIN_UNDER_ASAN 1
#endif
#endif

TEST(RandomForestDeathTest, OutOfAddressSpaceAtTheDefaultDepthSaysWhatToDo)
{
#ifdef PCL_TERRAIN_UNDER_ASAN
  GTEST_SKIP() << "under AddressSanitizer a failed operator new aborts instead of throwing std::bad_alloc";
#endif
  // As under `ulimit -v 4G`: OpenCV's 3.4 GB reservation for a depth-25 tree cannot be had.
  FeatureMatrix x;
  std::vector<int> y;
  noisyClasses(200, 11, 5, 1, x, y);
  const auto schema = schemaFor(11, 5);
  EXPECT_EXIT(trainWithLittleAddressSpace(x, y, schema), ::testing::ExitedWithCode(3),
              "max_depth = 25: OpenCV's RTrees reserves about 3.35544 GB of address space for a tree of that depth "
              "and the allocation failed; expected a smaller max_depth \\(20 reserves 0.1 GB\\) or a larger "
              "address-space limit \\(ulimit -v\\)");
}

/** Entries of the vote matrices of `forest` and of OpenCV's `trees` that differ on `test`; also
 * checks the single-sample votes() against the batch. */
int
votesDifferingFromOpenCv(const cv::ml::RTrees& trees, const RandomForest& forest, FeatureMatrix test)
{
  const int classes = forest.classCount();
  cv::Mat samples(static_cast<int>(test.rows()), static_cast<int>(test.cols()), CV_32F, test.data());
  cv::Mat cv_votes;
  trees.getVotes(samples, cv_votes, 0);
  EXPECT_EQ(cv_votes.rows, test.rows() + 1);
  for (int k = 0; k < classes; ++k)
    EXPECT_EQ(cv_votes.at<int>(0, k), k); // header row: class labels in ascending order
  const Eigen::MatrixXi votes = forest.votes(test);
  std::vector<int> one(static_cast<std::size_t>(classes));
  int differing = 0;
  for (int i = 0; i < test.rows(); ++i) {
    forest.votes(test.row(i).data(), one.data());
    for (int k = 0; k < classes; ++k) {
      differing += votes(i, k) != cv_votes.at<int>(i + 1, k);
      differing += one[static_cast<std::size_t>(k)] != votes(i, k);
    }
  }
  return differing;
}

/** Forests of several shapes: the inference layout packs the feature index into as few bits as
 * the feature count needs (none for one feature) and puts one sink per class in every tree. */
struct ForestShape {
  int features;
  int classes;
};

class FlattenedForest : public ::testing::TestWithParam<ForestShape> {};

TEST_P(FlattenedForest, VotesExactlyAsOpenCv)
{
  const auto [features, classes] = GetParam();
  FeatureMatrix x, test;
  std::vector<int> y, unused;
  noisyClasses(1500, features, classes, 3, x, y);
  noisyClasses(5003, features, classes, 4, test, unused); // not a multiple of the 8 lanes
  const auto schema = schemaFor(features, classes);
  const auto trees = pcl_terrain::trainOpenCvForest(x, y, schema);
  const auto forest = pcl_terrain::flattenOpenCvForest(*trees, schema);
  EXPECT_GT(forest.nodes().size(), 100u * 50u); // deep trees on overlapping classes
  EXPECT_EQ(votesDifferingFromOpenCv(*trees, forest, test), 0);
}

TEST_P(FlattenedForest, VotesAsOpenCvOnThresholdsTheirNeighboursNanAndInfinity)
{
  const auto [features, classes] = GetParam();
  FeatureMatrix x;
  std::vector<int> y;
  noisyClasses(1500, features, classes, 5, x, y);
  const auto schema = schemaFor(features, classes);
  const auto trees = pcl_terrain::trainOpenCvForest(x, y, schema);
  const auto forest = pcl_terrain::flattenOpenCvForest(*trees, schema);
  // Each value is a split threshold of its feature (which must go left), the float just above or
  // below it, NaN (right, as OpenCV's `val <= c` is false), −∞ or +∞.
  std::vector<std::vector<float>> thresholds(static_cast<std::size_t>(features));
  for (const auto& node : forest.nodes())
    if (node.feature >= 0)
      thresholds[static_cast<std::size_t>(node.feature)].push_back(node.threshold);
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::mt19937 rng{42};
  std::uniform_int_distribution<int> kind(0, 9);
  FeatureMatrix test(2001, features);
  int ties = 0;
  for (int i = 0; i < test.rows(); ++i)
    for (int j = 0; j < features; ++j) {
      const auto& candidates = thresholds[static_cast<std::size_t>(j)];
      const float c = candidates.empty() ? 0.0f : candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
      const int which = kind(rng);
      ties += which < 5;
      test(i, j) = which < 5    ? c
                   : which == 5 ? std::nextafter(c, inf)
                   : which == 6 ? std::nextafter(c, -inf)
                   : which == 7 ? std::numeric_limits<float>::quiet_NaN()
                   : which == 8 ? -inf
                                : inf;
    }
  ASSERT_GT(ties, test.size() / 3);
  EXPECT_EQ(votesDifferingFromOpenCv(*trees, forest, test), 0);
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         FlattenedForest,
                         ::testing::Values(ForestShape{11, 5}, ForestShape{1, 3}, ForestShape{2, 7}, ForestShape{40, 2}),
                         [](const auto& shape) {
                           return std::to_string(shape.param.features) + "features" +
                                  std::to_string(shape.param.classes) + "classes";
                         });

TEST(RandomForest, TreeOffsetsPastTheNodesAreRejectedNotRead)
{
  // Found by fuzz_model (corpus model/tree_offsets_past_the_nodes): offsets {0, 2, 0} end where
  // the zero nodes do, but tree 0 claims nodes 0 and 1.
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::fromNodes({}, {0, 2, 0}, schemaFor(3, 2)); })
                .find("forest: tree 0 ends at node 2; expected at most the 0 nodes"),
            npos);
}

TEST(RandomForest, TreeDeeperThanTheInferenceIndexAllowsIsRejectedAndOneAtTheLimitWorks)
{
  // 2^20 features leave 12 bits of a slot's word for the child pair: 4096 slots per tree, two of
  // them the sinks of the two classes. A chain of n inner nodes, inner j splitting feature j at 0
  // with a leaf of class 1 on the left (x <= 0) and the next inner node on the right, ends in a
  // leaf of class 0: 2n + 1 nodes.
  const auto schema = schemaFor(1 << 20, 2);
  const auto chain = [](std::int32_t inner) {
    std::vector<RandomForest::Node> nodes;
    for (std::int32_t j = 0; j < inner; ++j) {
      nodes.push_back({0.0f, j, 2 * j + 2});
      nodes.push_back({0.0f, -1, 1});
    }
    nodes.push_back({0.0f, -1, 0});
    return nodes;
  };
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::fromNodes(chain(2047), {0, 4095}, schema); })
                .find("tree 0 has 4095 nodes; with 1048576 features inference holds at most 4094 per tree"),
            npos);
  const auto forest = RandomForest::fromNodes(chain(2046), {0, 4093}, schema);
  FeatureMatrix test = FeatureMatrix::Ones(3, 1 << 20);
  test(1, 0) = 0.0f;    // left at the root
  test(2, 2045) = -1.0f; // left at the last inner node, the deepest pair
  EXPECT_EQ(forest.predict(test), (std::vector<int>{0, 1, 1}));
}

TEST(RandomForest, RejectsEmptyTrainingSetAndClassWithoutSamples)
{
  EXPECT_NE(errorMessage<InvalidInput>([] { RandomForest::train(FeatureMatrix(0, 3), {}, schemaFor(3, 2)); })
                .find("empty training set"),
            npos);
  FeatureMatrix x(4, 3);
  x.setRandom();
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::train(x, {0, 0, 2, 2}, schemaFor(3, 3)); })
                .find("class 'c1' has no training samples"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::train(x, {0, 1, 0, 1}, schemaFor(4, 2)); })
                .find("3 features; the schema names 4"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::train(x, {0, 1, 0, 5}, schemaFor(3, 2)); })
                .find("label 5"),
            npos);
  pcl_terrain::RandomForestParameters bad;
  bad.tree_count = 0;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { RandomForest::train(x, {0, 1, 0, 1}, schemaFor(3, 2), bad); })
                .find("tree_count = 0"),
            npos);
}

TEST(RandomForest, RejectsSamplesOfOtherFeatures)
{
  FeatureMatrix x;
  std::vector<int> y;
  noisyClasses(100, 4, 2, 5, x, y);
  pcl_terrain::RandomForestParameters parameters;
  parameters.tree_count = 3;
  const auto forest = RandomForest::train(x, y, schemaFor(4, 2), parameters);
  EXPECT_NE(errorMessage<InvalidInput>([&] { forest.probabilities(FeatureMatrix::Zero(2, 5)); })
                .find("samples have 5 features; the model (test) expects 4"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { forest.requireFeatures("ltp k=9", schemaFor(4, 2).feature_names); })
                .find("trained on feature set 'test', not 'ltp k=9'"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { forest.requireFeatures("test", {"f0", "f1", "fx", "f3"}); })
                .find("feature 2 is 'fx'; the model expects 'f2'"),
            npos);
  EXPECT_NO_THROW(forest.requireFeatures("test", schemaFor(4, 2).feature_names));
  EXPECT_NE(errorMessage<InvalidInput>([] { RandomForest().predict(FeatureMatrix::Zero(1, 1)); }).find("empty"), npos);
}

class ModelFile : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    FeatureMatrix x;
    std::vector<int> y;
    noisyClasses(300, 6, 3, 6, x, y);
    noisyClasses(200, 6, 3, 8, test_, y_test_);
    pcl_terrain::RandomForestParameters parameters;
    parameters.tree_count = 20;
    forest_ = RandomForest::train(x, y, schemaFor(6, 3), parameters);
    bytes_ = pcl_terrain::io::forestToBytes(forest_);
  }
  RandomForest forest_;
  FeatureMatrix test_;
  std::vector<int> y_test_;
  std::string bytes_;
};

TEST_F(ModelFile, RoundTripKeepsSchemaAndVotes)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const auto path = scratch.file("model.forest");
  pcl_terrain::io::writeForest(path, forest_);
  const auto loaded = pcl_terrain::io::readForest(path);
  EXPECT_EQ(loaded.schema().feature_set, "test");
  EXPECT_EQ(loaded.schema().feature_names, forest_.schema().feature_names);
  EXPECT_EQ(loaded.schema().class_names, forest_.schema().class_names);
  EXPECT_EQ(loaded.treeCount(), 20);
  EXPECT_EQ(loaded.votes(test_), forest_.votes(test_));
}

TEST_F(ModelFile, CorruptTruncatedOrForeignFilesAreClearErrors)
{
  std::string flipped = bytes_;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x40);
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::forestFromBytes(flipped, "m.forest"); })
                .find("m.forest: model file corrupt or truncated (checksum mismatch)"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::forestFromBytes(bytes_.substr(0, 100), "m.forest"); })
                .find("checksum"),
            npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::forestFromBytes("ply\nformat ascii", "m.forest"); })
                .find("not a pcl_terrain model file"),
            npos);
  std::string other_version = bytes_;
  other_version[8] = 7;
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::forestFromBytes(other_version, "m.forest"); })
                .find("model format version 7; this build reads versions 1 to 2"),
            npos);
  EXPECT_NE(errorMessage<pcl_terrain::IoError>([] { pcl_terrain::io::readForest("/nonexistent/m.forest"); })
                .find("cannot open"),
            npos);
}

TEST_F(ModelFile, StructurallyInvalidTreesAreRejectedEvenWithAValidChecksum)
{
  std::vector<RandomForest::Node> nodes = forest_.nodes();
  const auto inner = std::find_if(nodes.begin(), nodes.end(), [](const auto& n) { return n.feature >= 0; });
  ASSERT_NE(inner, nodes.end());
  inner->right = 1 << 20; // would read out of bounds
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::fromNodes(nodes, forest_.treeOffsets(), forest_.schema()); })
                .find("right child"),
            npos);
  nodes = forest_.nodes();
  nodes.front().feature = 6;
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::fromNodes(nodes, forest_.treeOffsets(), forest_.schema()); })
                .find("splits on feature 6"),
            npos);
  // A node whose feature index is neither a leaf's -1 nor a feature: the index is the fault.
  nodes = forest_.nodes();
  const auto leaf = std::find_if(nodes.begin(), nodes.end(), [](const auto& n) { return n.feature < 0; });
  leaf->feature = -5;
  EXPECT_NE(errorMessage<InvalidInput>([&] { RandomForest::fromNodes(nodes, forest_.treeOffsets(), forest_.schema()); })
                .find("has feature index -5; expected -1 (a leaf) or a feature in [0, "),
            npos);
}

} // namespace
