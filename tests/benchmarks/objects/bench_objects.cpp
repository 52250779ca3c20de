// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// Objects above the ground (§6.6, Tab. 6.4: clustering 2.4 ms per cloud, features 0.1 ms and
// classification 0.1 ms per object in the dissertation). Clustering (r = 0.2 m) of the points
// above the ground plane, ours and stock pcl::EuclideanClusterExtraction with a k-d tree on the
// same points, checked once to give the same clusters; then features (B = 14) and a 100-tree
// forest over six classes per object.

#include <benchmark_inputs.h>

#include <pcl_terrain/objects/above_ground_filter.h>
#include <pcl_terrain/objects/euclidean_clusterer.h>
#include <pcl_terrain/objects/object_features.h>

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using pcl_terrain_test::BenchCloud;
using pcl_terrain_test::StagedFrame;

// Stock PCL as ours is configured (r = 0.2 m, at least 5 points), with the exact k-d tree: on
// an organized cloud it would otherwise pick OrganizedNeighbor, which assumes a pinhole camera.
pcl::EuclideanClusterExtraction<pcl::PointXYZI>
stockExtraction(const StagedFrame& frame, const pcl::IndicesPtr& above)
{
  pcl::EuclideanClusterExtraction<pcl::PointXYZI> stock;
  stock.setInputCloud(frame.valid);
  stock.setIndices(above);
  stock.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZI>>(false));
  stock.setClusterTolerance(0.2);
  stock.setMinClusterSize(5);
  return stock;
}

std::vector<pcl::PointIndices>
ourClusters(const StagedFrame& frame, const pcl::IndicesPtr& above, int window)
{
  pcl_terrain::EuclideanClusterer<pcl::PointXYZI> clusterer;
  clusterer.setInputCloud(frame.valid);
  clusterer.setIndices(above);
  clusterer.setWindowHalfSize(window);
  std::vector<pcl::PointIndices> clusters;
  clusterer.extract(clusters);
  return clusters;
}

std::vector<pcl::Indices>
canonical(const std::vector<pcl::PointIndices>& clusters)
{
  std::vector<pcl::Indices> sets;
  for (const auto& cluster : clusters)
    sets.push_back(cluster.indices);
  std::sort(sets.begin(), sets.end());
  return sets;
}

// A 100-tree forest over the frame's objects: their features jittered, with random classes, so
// that the trees grow as deep as on overlapping real classes.
pcl_terrain::RandomForest
objectForest(const pcl_terrain::FeatureMatrix& objects)
{
  std::mt19937 rng{42};
  std::normal_distribution<float> noise(0.0f, 0.3f);
  std::uniform_int_distribution<int> any_class(0, 5), row(0, static_cast<int>(objects.rows()) - 1);
  constexpr int n = 3000;
  pcl_terrain::FeatureMatrix x(n, objects.cols());
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) {
    const int r = row(rng);
    for (int j = 0; j < x.cols(); ++j)
      x(i, j) = objects(r, j) * (1.0f + noise(rng));
    y[static_cast<std::size_t>(i)] = i < 6 ? i : (r + any_class(rng) / 4) % 6;
  }
  return pcl_terrain::RandomForest::train(x, y, pcl_terrain::objectModelSchema(pcl_terrain::default_object_histogram_bins));
}

void
registerFrame(const StagedFrame& frame)
{
  pcl_terrain::AboveGroundFilter<pcl::PointXYZI> filter;
  filter.setInputCloud(frame.valid);
  filter.setIndices(frame.kept);
  filter.setGroundTransform(frame.ground.ground_T_sensor);
  const auto above = pcl::make_shared<pcl::Indices>();
  filter.filter(*above);
  const auto ours = ourClusters(frame, above, 2);
  if (ours.empty() || canonical(ours) != canonical([&] {
        std::vector<pcl::PointIndices> stock;
        stockExtraction(frame, above).extract(stock);
        return stock;
      }()) ||
      canonical(ourClusters(frame, above, 0)) != canonical(ours))
    pcl_terrain_test::benchmarkFailure(frame.name + ": ours and stock PCL give other clusters");
  const auto points = static_cast<std::int64_t>(above->size());
  std::fprintf(stderr, "%s: %zu points above the ground, %zu clusters\n", frame.name.c_str(), above->size(),
               ours.size());

  for (const int window : {2, 0})
    pcl_terrain_test::registerStage("objects/" + frame.name + "/ours_clustering" + (window == 0 ? "_no_window" : ""),
                                    points, [&frame, above, window] {
                                      pcl_terrain::EuclideanClusterer<pcl::PointXYZI> clusterer;
                                      clusterer.setWindowHalfSize(window);
                                      return [&frame, above, clusterer, clusters = std::vector<pcl::PointIndices>()]() mutable {
                                        clusterer.setInputCloud(frame.valid);
                                        clusterer.setIndices(above);
                                        clusterer.extract(clusters);
                                        return clusters.data();
                                      };
                                    });
  pcl_terrain_test::registerStage("objects/" + frame.name + "/pcl_clustering", points, [&frame, above] {
    // As PCL is used per frame: the tree is rebuilt on every extract().
    return [stock = stockExtraction(frame, above), clusters = std::vector<pcl::PointIndices>()]() mutable {
      stock.extract(clusters);
      return clusters.data();
    };
  });

  // Per object: items = objects, so that the reported time / items is the time per object.
  pcl_terrain::ObjectFeatureExtractor<pcl::PointXYZI> extractor;
  extractor.setInputCloud(frame.valid);
  extractor.setGroundTransform(frame.ground.ground_T_sensor);
  pcl_terrain::ObjectFeatures features;
  extractor.compute(ours, features);
  const auto forest = std::make_shared<pcl_terrain::RandomForest>(objectForest(features.values));
  const auto objects = static_cast<std::int64_t>(ours.size());
  pcl_terrain_test::registerStage("objects/" + frame.name + "/features", objects, [&frame, ours] {
    return [&frame, ours, extractor = pcl_terrain::ObjectFeatureExtractor<pcl::PointXYZI>(),
            features = pcl_terrain::ObjectFeatures()]() mutable {
      extractor.setInputCloud(frame.valid);
      extractor.setGroundTransform(frame.ground.ground_T_sensor);
      extractor.compute(ours, features);
      return features.values.data();
    };
  });
  pcl_terrain_test::registerStage("objects/" + frame.name + "/forest_100_trees", objects,
                                  [forest, values = features.values] {
                                    return [forest, values, p = pcl_terrain::FeatureMatrix()]() mutable {
                                      p = forest->probabilities(values);
                                      return p.data();
                                    };
                                  });
}

} // namespace

int
main(int argc, char** argv)
{
  return pcl_terrain_test::runStageBenchmarks(argc, argv, registerFrame);
}
