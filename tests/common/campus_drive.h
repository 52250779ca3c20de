// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/spatial_model.h>
#include <pcl_terrain/features/image_cell_features.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/io/training_data.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>

#include <algorithm>
#include <string>
#include <vector>

namespace pcl_terrain_test {

/** The bundled simulated drive (43 frames, images on some), its config and small forests
 * trained on its own frames: enough to exercise the classifier and the map on real pipeline
 * output (not to measure accuracy). */
struct CampusDrive {
  pcl_terrain::io::Drive drive;
  pcl_terrain::PipelineConfig config;
  std::vector<pcl_terrain::LidarGridFrame> frames;
  pcl_terrain::RandomForest lidar_forest;
  pcl_terrain::CameraClassifier camera;
  pcl_terrain::crf::SpatialModel spatial;

  /** The five terrain classes of the drive: the forests' classes (obstacle cells are not classified). */
  static std::vector<std::string>
  terrainClasses(const pcl_terrain::io::DriveInfo& info)
  {
    std::vector<std::string> names;
    for (const auto& name : info.class_names)
      if (name != pcl_terrain::obstacle_class_name)
        names.push_back(name);
    return names;
  }

  /** The drive with forests of 10 trees, loaded once (tests). */
  static const CampusDrive&
  get()
  {
    static const CampusDrive campus = load(10);
    return campus;
  }

  /** The drive with forests of `trees` trees (benchmarks: the dissertation's 100). */
  static CampusDrive
  load(int tree_count);

private:
  /** Trains on the samples whose class has a new number. */
  static pcl_terrain::RandomForest
  trainOn(const pcl_terrain::FeatureMatrix& samples, const std::vector<int>& labels, const std::vector<int>& renumbered,
          const pcl_terrain::ModelSchema& schema, const pcl_terrain::RandomForestParameters& trees)
  {
    pcl_terrain::FeatureMatrix kept(0, samples.cols());
    std::vector<int> kept_labels;
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (renumbered[static_cast<std::size_t>(labels[i])] >= 0) {
        kept.conservativeResize(kept.rows() + 1, Eigen::NoChange);
        kept.row(kept.rows() - 1) = samples.row(static_cast<Eigen::Index>(i));
        kept_labels.push_back(renumbered[static_cast<std::size_t>(labels[i])]);
      }
    return pcl_terrain::RandomForest::train(kept, kept_labels, schema, trees);
  }
};

inline CampusDrive
CampusDrive::load(int tree_count)
{
  using namespace pcl_terrain;
  CampusDrive c;
  c.drive = io::readDrive(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default");
  c.config = io::loadPipelineConfig(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/fx6_dataset2.yaml");
  const std::vector<std::string> classes = terrainClasses(c.drive.info);
  const int terrain = static_cast<int>(classes.size());
  LidarGridPipeline pipeline(c.config);
  FeatureMatrix lidar_samples(0, lidar_feature_count), image_samples;
  std::vector<int> lidar_labels, image_labels;
  ImageFeatureParameters image_features;
  image_features.type = ImageFeatureType::mean_rgb;
  for (const auto& drive_frame : c.drive.frames) {
    c.frames.push_back(pipeline.process(drive_frame.cloud));
    const LidarGridFrame& frame = c.frames.back();
    const std::vector<int> truth = majorityCellLabels(frame.grid, drive_frame.labels, static_cast<int>(c.drive.info.class_names.size()));
    for (std::size_t r = 0; r < frame.features.cells.size(); ++r) {
      const int cell = frame.features.cells[r];
      const int label = truth[static_cast<std::size_t>(cell)];
      if (frame.grid.isClassifiable(cell) && label >= 0 && label < terrain) {
        lidar_samples.conservativeResize(lidar_samples.rows() + 1, Eigen::NoChange);
        lidar_samples.row(lidar_samples.rows() - 1) = frame.features.values.row(static_cast<Eigen::Index>(r));
        lidar_labels.push_back(label);
      }
    }
    if (drive_frame.image.empty())
      continue;
    const ImageCellFeatures seen = ImageCellFeatureExtractor(image_features).compute(drive_frame.image, frame.grid, c.drive.info.calibration.camera);
    for (std::size_t r = 0; r < seen.cells.size(); ++r) {
      const int label = truth[static_cast<std::size_t>(seen.cells[r])];
      if (label >= 0 && label < terrain) {
        image_samples.conservativeResize(image_samples.rows() + 1, seen.values.cols());
        image_samples.row(image_samples.rows() - 1) = seen.values.row(static_cast<Eigen::Index>(r));
        image_labels.push_back(label);
      }
    }
  }
  // The forests know the classes both sensors saw, renumbered in the drive's order.
  std::vector<int> renumbered(static_cast<std::size_t>(terrain), no_class);
  std::vector<std::string> seen_classes;
  for (int k = 0; k < terrain; ++k)
    if (std::count(lidar_labels.begin(), lidar_labels.end(), k) > 0 && std::count(image_labels.begin(), image_labels.end(), k) > 0) {
      renumbered[static_cast<std::size_t>(k)] = static_cast<int>(seen_classes.size());
      seen_classes.push_back(classes[static_cast<std::size_t>(k)]);
    }
  RandomForestParameters trees;
  trees.tree_count = tree_count;
  c.lidar_forest = trainOn(lidar_samples, lidar_labels, renumbered,
                           {io::lidar_feature_set, std::vector<std::string>(lidar_feature_names.begin(), lidar_feature_names.end()), seen_classes}, trees);
  c.camera.features = image_features;
  c.camera.forest = trainOn(image_samples, image_labels, renumbered,
                            {imageFeatureSetName(image_features), imageFeatureNames(image_features.type), seen_classes}, trees);
  const int k_seen = static_cast<int>(seen_classes.size());
  // Neighbours share their class with probability 0.8.
  c.spatial.adjacency.conditional = Eigen::MatrixXd::Constant(k_seen, k_seen, 0.2 / (k_seen - 1));
  c.spatial.adjacency.conditional.diagonal().setConstant(0.8);
  c.spatial.adjacency.prior = Eigen::VectorXd::Constant(k_seen, 1.0 / k_seen);
  return c;
}

} // namespace pcl_terrain_test
