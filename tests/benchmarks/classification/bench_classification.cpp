// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Cell-wise classification of one FX6 frame (Tab. 4.5, 5.3): the flattened forest beside OpenCV's
// RTrees::predict on the same cells, and the camera descriptors for the whole grid on a 640 × 480 image.

#include <pcl_terrain/classification/opencv_forest.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include <cstdio>
#include <cstdlib>
#include <random>

namespace {

[[noreturn]] void
setupFailure(const char* what)
{
  std::fprintf(stderr, "BENCHMARK SETUP CHECK FAILED: %s\n", what);
  std::abort();
}

/** The campus frame through the LiDAR pipeline, and a 100-tree forest trained around its cells. */
struct ForestInput {
  pcl_terrain::LidarGridFrame frame;
  pcl_terrain::FeatureMatrix cells; // features of every non-empty cell
  cv::Ptr<cv::ml::RTrees> opencv;
  pcl_terrain::RandomForest forest;
};

const ForestInput&
forestInput()
{
  static const ForestInput input = [] {
    ForestInput in;
    const auto labelled = pcl_terrain::io::readCloud(PCL_TERRAIN_SAMPLES_DIR "/data/fx6_campus_frame.pcd");
    pcl_terrain::LidarGridPipeline pipeline;
    in.frame = pipeline.process(labelled.cloud);
    in.cells = in.frame.features.values.cast<float>();
    const auto cell_labels = pcl_terrain::majorityCellLabels(in.frame.grid, labelled.labels,
                                                             static_cast<int>(labelled.class_names.size()));
    // Training set: the frame's cells jittered, with their ground truth and 20 % label noise, so
    // that the trees are as deep as on overlapping real classes.
    pcl_terrain::ModelSchema schema;
    schema.feature_set = "lidar";
    schema.feature_names.assign(pcl_terrain::lidar_feature_names.begin(), pcl_terrain::lidar_feature_names.end());
    schema.class_names = {"asphalt", "cobblestones", "grass", "gravel", "tiles"};
    const Eigen::RowVectorXf deviation =
        ((in.cells.rowwise() - in.cells.colwise().mean()).array().square().colwise().mean()).sqrt();
    std::mt19937 rng{42};
    std::normal_distribution<float> noise(0.0f, 0.2f);
    std::uniform_int_distribution<int> any_class(0, 4), row(0, static_cast<int>(in.cells.rows()) - 1);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    constexpr int n = 10000;
    pcl_terrain::FeatureMatrix x(n, pcl_terrain::lidar_feature_count);
    std::vector<int> y(n);
    for (int i = 0; i < n; ++i) {
      const int r = i < 5 ? i : row(rng); // every class present
      for (int j = 0; j < x.cols(); ++j)
        x(i, j) = in.cells(r, j) + noise(rng) * deviation[j];
      const int truth = cell_labels[static_cast<std::size_t>(in.frame.features.cells[static_cast<std::size_t>(r)])];
      y[static_cast<std::size_t>(i)] = i < 5 ? i : (truth >= 0 && truth < 5 && u(rng) > 0.2f ? truth : any_class(rng));
    }
    in.opencv = pcl_terrain::trainOpenCvForest(x, y, schema);
    in.forest = pcl_terrain::flattenOpenCvForest(*in.opencv, schema);
    // Checked once, outside timing: both give the same class for every cell.
    cv::Mat samples(static_cast<int>(in.cells.rows()), static_cast<int>(in.cells.cols()), CV_32F,
                    const_cast<float*>(in.cells.data()));
    cv::Mat predicted;
    in.opencv->predict(samples, predicted);
    cv::Mat votes;
    in.opencv->getVotes(samples, votes, 0);
    const Eigen::MatrixXi ours = in.forest.votes(in.cells);
    for (int i = 0; i < samples.rows; ++i)
      for (int k = 0; k < 5; ++k)
        if (ours(i, k) != votes.at<int>(i + 1, k))
          setupFailure("flattened forest and RTrees disagree");
    return in;
  }();
  return input;
}

void
BM_ForestFlattened(benchmark::State& state)
{
  const auto& in = forestInput();
  for (auto _ : state) {
    const pcl_terrain::FeatureMatrix p = in.forest.probabilities(in.cells);
    benchmark::DoNotOptimize(p.data());
  }
  state.SetItemsProcessed(state.iterations() * in.cells.rows());
  state.counters["cells"] = static_cast<double>(in.cells.rows());
  state.counters["nodes"] = static_cast<double>(in.forest.nodes().size());
}
BENCHMARK(BM_ForestFlattened)->Unit(benchmark::kMicrosecond);

void
BM_OpenCvRTreesPredict(benchmark::State& state)
{
  const auto& in = forestInput();
  cv::setNumThreads(1);
  cv::Mat samples(static_cast<int>(in.cells.rows()), static_cast<int>(in.cells.cols()), CV_32F,
                  const_cast<float*>(in.cells.data()));
  cv::Mat votes;
  for (auto _ : state) {
    in.opencv->getVotes(samples, votes, 0); // per-class votes, what p(y|x) needs
    benchmark::DoNotOptimize(votes.data);
  }
  state.SetItemsProcessed(state.iterations() * in.cells.rows());
  state.counters["cells"] = static_cast<double>(in.cells.rows());
}
BENCHMARK(BM_OpenCvRTreesPredict)->Unit(benchmark::kMicrosecond);

void
BM_OpenCvRTreesPredictLabel(benchmark::State& state)
{
  const auto& in = forestInput();
  cv::setNumThreads(1);
  cv::Mat samples(static_cast<int>(in.cells.rows()), static_cast<int>(in.cells.cols()), CV_32F,
                  const_cast<float*>(in.cells.data()));
  cv::Mat labels;
  for (auto _ : state) {
    in.opencv->predict(samples, labels);
    benchmark::DoNotOptimize(labels.data);
  }
  state.SetItemsProcessed(state.iterations() * in.cells.rows());
}
BENCHMARK(BM_OpenCvRTreesPredictLabel)->Unit(benchmark::kMicrosecond);

/** A 640 × 480 camera at the LiDAR origin, aligned with the (pitched-down) FX6; a seeded texture. */
struct ImageInput {
  pcl_terrain::CameraModel camera;
  cv::Mat image;
  std::vector<pcl_terrain::CellPatch> usable;
};

const ImageInput&
imageInput()
{
  static const ImageInput input = [] {
    ImageInput in;
    Eigen::Matrix3d level;
    level << 0, -1, 0, 0, 0, -1, 1, 0, 0; // camera x = −y, y = −z, z = x of the LiDAR
    in.camera.camera_T_lidar.linear() = level;
    in.image.create(480, 640, CV_8UC3);
    cv::theRNG().state = 42;
    cv::randu(in.image, cv::Scalar::all(0), cv::Scalar::all(256));
    for (auto& patch : pcl_terrain::projectCellPatches(forestInput().frame.grid, in.camera))
      if (patch.usable)
        in.usable.push_back(std::move(patch));
    if (in.usable.size() < 50)
      setupFailure("fewer than 50 usable cell patches: the camera does not see the grid");
    return in;
  }();
  return input;
}

/** One descriptor (LTP with k = 9, as §4.6 found best) for the usable patches of the frame. */
void
BM_ImageFeaturesWholeGrid(benchmark::State& state, pcl_terrain::ImageFeatureType type)
{
  const auto& in = imageInput();
  pcl_terrain::ImageFeatureParameters parameters;
  parameters.type = type;
  const pcl_terrain::ImageCellFeatureExtractor extractor(parameters);
  int pixels = 0;
  for (const auto& patch : in.usable)
    pixels += patch.pixel_count;
  for (auto _ : state) {
    const pcl_terrain::FeatureMatrix values = extractor.computePatches(in.image, in.usable);
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(in.usable.size()));
  state.SetLabel(pcl_terrain::imageFeatureSetName(parameters));
  state.counters["cells"] = static_cast<double>(in.usable.size());
  state.counters["pixels"] = pixels;
}
// The dissertation's LBP and LTP beside the descriptors of issue 16 and the recommended set.
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, lbp, pcl_terrain::ImageFeatureType::lbp)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, ltp, pcl_terrain::ImageFeatureType::ltp)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, colour, pcl_terrain::ImageFeatureType::colour)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, opponent_lbp, pcl_terrain::ImageFeatureType::opponent_lbp)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, lbp_riu2, pcl_terrain::ImageFeatureType::lbp_riu2)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ImageFeaturesWholeGrid, colour_texture, pcl_terrain::ImageFeatureType::colour_texture)
    ->Unit(benchmark::kMicrosecond);

void
BM_LtpWithProjection(benchmark::State& state)
{
  const auto& in = imageInput();
  const pcl_terrain::ImageCellFeatureExtractor extractor;
  const auto& grid = forestInput().frame.grid;
  for (auto _ : state) {
    const auto features = extractor.compute(in.image, grid, in.camera);
    benchmark::DoNotOptimize(features.values.data());
  }
  state.counters["grid_cells"] = grid.size();
}
BENCHMARK(BM_LtpWithProjection)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
