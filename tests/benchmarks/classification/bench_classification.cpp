// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Cell-wise classification of one FX6 frame (Tab. 4.5, 5.3): the flattened forest beside OpenCV's
// RTrees::predict on the same cells. The camera descriptors for the whole grid are in
// tests/benchmarks/features/bench_image_features.cpp.

#include <pcl_terrain/classification/opencv_forest.h>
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

} // namespace

BENCHMARK_MAIN();
