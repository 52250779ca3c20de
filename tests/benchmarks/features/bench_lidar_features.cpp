// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The LiDAR half of the cell-wise classification of one FX6 frame for each LiDAR feature set
// (issue 16: the recommended set's features + forest ≤ 0.5 ms): the 11 features of Eq. 4.4 as the
// pipeline computes them, the set's extra columns (lidarFeatureMatrix()) and the 100-tree forest
// on the classifiable cells (TerrainClassifier::classifyLidar()); for the normalized sets also
// `features_raw_pipeline/`, a pipeline not given the set (LidarGridPipeline::setFeatureSet()), whose
// frames lidarFeatureMatrix() extracts a second time — what every frame cost before. The forests are trained on the
// labelled campus drive in samples/, so their depth is that of real overlapping classes. There is
// no stock PCL or OpenCV counterpart of the features; bench_classification has the forest beside
// OpenCV's RTrees.

#include <pcl_terrain/features/lidar_feature_set.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>
#include <pcl_terrain/training/training_data.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace {

const std::string samples_dir = PCL_TERRAIN_SAMPLES_DIR;

/** The campus frame through the LiDAR pipeline. */
const pcl_terrain::LidarGridFrame&
campusFrame()
{
  static const pcl_terrain::LidarGridFrame frame = [] {
    pcl_terrain::LidarGridPipeline pipeline;
    return pipeline.process(pcl_terrain::io::readCloud(samples_dir + "/data/fx6_campus_frame.pcd").cloud);
  }();
  return frame;
}

/** A classifier with a 100-tree forest trained on the campus drive's cells in feature set `set`. */
const pcl_terrain::TerrainClassifier&
classifierFor(const std::string& set)
{
  static std::map<std::string, pcl_terrain::TerrainClassifier> classifiers;
  const auto found = classifiers.find(set);
  if (found != classifiers.end())
    return found->second;
  pcl_terrain::training::TrainingDataOptions options;
  options.features = set;
  options.config_file = samples_dir + "/config/fx6_dataset2.yaml";
  const pcl_terrain::SampleSet samples =
      pcl_terrain::training::loadTrainingData({samples_dir + "/drives/campus_default"}, options);
  const auto forest = pcl_terrain::RandomForest::train(samples.values, samples.labels, samples.schema);
  if (forest.schema().feature_names != pcl_terrain::lidarFeatureSetColumns(pcl_terrain::lidarFeatureSetFromName(set, "bench")))
  {
    std::fprintf(stderr, "BENCHMARK SETUP CHECK FAILED: %s has other columns\n", set.c_str());
    std::abort();
  }
  return classifiers.emplace(set, pcl_terrain::TerrainClassifier(forest)).first->second;
}

/** The set's features alone: Eq. 4.4 (as the pipeline's stage, on the set's intensities if
 * `set_up_front`, else raw) and the set's own columns. */
void
BM_LidarSetFeatures(benchmark::State& state, const std::string& set_name, bool set_up_front)
{
  pcl_terrain::LidarGridFrame frame = campusFrame();
  const pcl_terrain::LidarFeatureSet set = pcl_terrain::lidarFeatureSetFromName(set_name, "bench");
  pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI> extractor;
  extractor.setIntensityNormalization(set_up_front && set.normalized_intensity);
  extractor.setInputCloud(frame.valid);
  extractor.setTerrainGrid(frame.grid);
  for (auto _ : state) {
    extractor.compute(frame.features);
    const pcl_terrain::FeatureMatrix x = pcl_terrain::lidarFeatureMatrix(frame, set);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["cells"] = static_cast<double>(frame.features.cells.size());
}

/** Features + forest of one frame, what the pipeline spends on the LiDAR classification. */
void
BM_LidarSetFeaturesAndForest(benchmark::State& state, const std::string& set_name)
{
  const pcl_terrain::TerrainClassifier& classifier = classifierFor(set_name);
  pcl_terrain::LidarGridFrame frame = campusFrame();
  pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI> extractor;
  extractor.setIntensityNormalization(classifier.lidarFeatureSet().normalized_intensity);
  extractor.setInputCloud(frame.valid);
  extractor.setTerrainGrid(frame.grid);
  int cells = 0;
  for (auto _ : state) {
    extractor.compute(frame.features);
    const pcl_terrain::TerrainClassification result = classifier.classifyLidar(frame);
    cells = result.lidar_cells;
    benchmark::DoNotOptimize(result.probabilities.values.data());
  }
  state.counters["classified_cells"] = cells;
  state.counters["nodes"] = static_cast<double>(classifier.lidarForest().nodes().size());
}

void
registerSets()
{
  for (const char* set : pcl_terrain::lidar_feature_set_names) {
    benchmark::RegisterBenchmark((std::string("features/") + set).c_str(), BM_LidarSetFeatures, std::string(set), true)
        ->Unit(benchmark::kMicrosecond);
    if (pcl_terrain::lidarFeatureSetFromName(set, "bench").normalized_intensity)
      benchmark::RegisterBenchmark((std::string("features_raw_pipeline/") + set).c_str(), BM_LidarSetFeatures,
                                   std::string(set), false)
          ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("features_and_forest/") + set).c_str(), BM_LidarSetFeaturesAndForest,
                                 std::string(set))
        ->Unit(benchmark::kMicrosecond);
  }
}

} // namespace

int
main(int argc, char** argv)
{
  registerSets();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
